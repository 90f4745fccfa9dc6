# mensura-cli: thin subcommands over mensura_core (one file each).
add_executable(mensura-cli
  main.cpp
  CommandLine.cpp
  CommonOptions.cpp
  MeshInput.cpp
  PredictionOptions.cpp
  MeasureCommand.cpp
  BenchCommand.cpp
  ImportMakeHumanCommand.cpp
  BenchMakeHuman.cpp
  BenchMeasure.cpp
  BenchLoad.cpp
  BenchMeshIo.cpp
  BenchReal.cpp
  BenchMass.cpp
  TrainCommand.cpp PredictCommand.cpp BenchPipeline.cpp
  EvalCommand.cpp
  SynthCommand.cpp
  ManikinsCommand.cpp
  ConvertCommand.cpp
  MeasurementsCommand.cpp
  ExportFlags.cpp
  ProgressLine.cpp
)
target_link_libraries(mensura-cli PRIVATE mensura_core mensura_warnings)
if(TARGET mensura_render) # not in GUI-less builds (the fuzz preset)
  target_sources(mensura-cli PRIVATE RenderCommand.cpp)
  target_sources(mensura-cli PRIVATE EvalPlots.cpp)
  target_link_libraries(mensura-cli PRIVATE mensura_render)
  target_compile_definitions(mensura-cli PRIVATE MENSURA_CLI_HAS_RENDER)
endif()
install(TARGETS mensura-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
