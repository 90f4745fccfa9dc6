# mensura_core: the algorithms. Eigen, OpenMesh, LBFGS++, zlib (for .gz) and tinygltf (for .glb)
# only; no Qt, no VTK, so the CLI and the tests need no display.
add_library(mensura_core STATIC)
target_include_directories(mensura_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(mensura_core
  PUBLIC Eigen3::Eigen lbfgspp Threads::Threads
  PRIVATE mensura_warnings OpenMeshCore ZLIB::ZLIB TinyGLTF::TinyGLTF)
target_compile_definitions(mensura_core PUBLIC MENSURA_VERSION="${PROJECT_VERSION}")
set_target_properties(mensura_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Each folder adds its own sources with target_sources(mensura_core PRIVATE ...).
foreach(dir common mesh io measure model fit population eval)
  add_subdirectory(${dir})
endforeach()
