# mensura_render: VTK scenes of a body (mesh, colour maps, measurement overlays), offscreen
# snapshots and charts. No Qt: the GUI's viewport hosts these scenes, and the CLI renders them
# offscreen for the evaluation's pictures.
add_library(mensura_render STATIC
  BodyScene.cpp
  CameraViews.cpp
  ColourMaps.cpp
  MeasurementOverlay.cpp
  Snapshot.cpp
  SurfaceDifference.cpp
  Charts.cpp PictureStrip.cpp
)
target_include_directories(mensura_render PUBLIC "${PROJECT_SOURCE_DIR}")
# X11: to find out whether there is a display before VTK aborts for want of one.
find_package(X11 REQUIRED)
target_link_libraries(mensura_render PUBLIC mensura_core ${VTK_LIBRARIES}
  PRIVATE mensura_warnings X11::X11)
vtk_module_autoinit(TARGETS mensura_render MODULES ${VTK_LIBRARIES})
