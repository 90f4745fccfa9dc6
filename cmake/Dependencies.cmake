# Debian 12 packages only; see tools/install-deps.sh for the package names.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED CONFIG) # targets OpenMeshCore, OpenMeshTools; no version file
find_package(ZLIB REQUIRED)            # reads MakeHuman's .target.gz files
find_package(Threads REQUIRED)
find_package(TinyGLTF REQUIRED CONFIG) # libtinygltf-dev: writes glTF 2.0 binary (.glb)

# LBFGS++ 0.1.0 is header-only in /usr/include and ships no CMake config.
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h REQUIRED)
add_library(lbfgspp INTERFACE)
target_include_directories(lbfgspp SYSTEM INTERFACE "${LBFGSPP_INCLUDE_DIR}")
target_link_libraries(lbfgspp INTERFACE Eigen3::Eigen)

if(MENSURA_BUILD_GUI OR MENSURA_BUILD_TESTS)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGLWidgets OpenGL Test)
endif()
if(MENSURA_BUILD_GUI)
  # Not VTK's GUISupportQt: Debian builds it for Qt5. The viewport hosts a plain
  # vtkGenericOpenGLRenderWindow in a Qt6 QOpenGLWidget instead.
  find_package(VTK REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersCore FiltersSources FiltersGeneral
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
    InteractionStyle InteractionWidgets IOImage ChartsCore ViewsContext2D RenderingContextOpenGL2)
endif()
