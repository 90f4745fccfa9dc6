cmake_minimum_required(VERSION 3.25)

# The one place the version is set; binaries, the .deb and the man pages read it from here.
project(Mensura VERSION 0.1.0
  DESCRIPTION "Realistic 3D human bodies from anthropometric measurements"
  LANGUAGES C CXX) # C is needed: VTK's config probes MPI::MPI_C.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MENSURA_BUILD_GUI "Build the Qt6 designer (mensura) and the VTK render library" ON)
option(MENSURA_BUILD_TESTS "Build the test suite" ON)
option(MENSURA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MENSURA_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(cmake/CompilerSettings.cmake)
include(cmake/Dependencies.cmake)

# Where installed binaries find resources; the build tree uses the source folder.
include(GNUInstallDirs)
set(MENSURA_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/mensura")

add_subdirectory(core)
if(MENSURA_BUILD_GUI)
  add_subdirectory(render) # also used by mensura-cli for offscreen pictures and charts
endif()
add_subdirectory(app/mensura-cli)
if(MENSURA_BUILD_GUI)
  add_subdirectory(ui)
  add_subdirectory(app/mensura)
endif()
if(MENSURA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MENSURA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(packaging)
