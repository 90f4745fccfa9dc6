# mensura_ui: Qt6 widgets, the VTK viewport (a QOpenGLWidget hosting
# vtkGenericOpenGLRenderWindow) and the prediction worker.
add_library(mensura_ui STATIC
  Automation.cpp
  BodyView.cpp
  BuiltInPopulation.cpp
  Design.cpp
  DesignFiles.cpp
  DesignSession.cpp
  DisplayValue.cpp
  DropOpener.cpp
  ErrorTable.cpp
  ExportDialog.cpp
  Icons.cpp
  LatencyProbe.cpp
  LoadingPanel.cpp
  ManikinDialog.cpp
  MainWindow.cpp
  MeasurementPanel.cpp
  ModelLoader.cpp
  OpenTarget.cpp
  ParametersPanel.cpp
  PopulationChoice.cpp
  PredictionWorker.cpp
  Presets.cpp
  RecoveryFile.cpp
  Report.cpp
  SurfaceFormat.cpp
  Viewport.cpp
)
set_target_properties(mensura_ui PROPERTIES AUTOMOC ON)
target_include_directories(mensura_ui PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(mensura_ui
  PUBLIC mensura_render Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL
  PRIVATE mensura_warnings)
