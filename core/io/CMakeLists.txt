target_sources(mensura_core PRIVATE AtomicFile.cpp AtomicFolder.cpp FileBytes.cpp MeshBuilder.cpp
  MeshContents.cpp MeshFile.cpp ObjFile.cpp OffFile.cpp PlyFile.cpp StlFile.cpp GlbFile.cpp
  MeshExport.cpp TemporaryPath.cpp)
target_sources(mensura_core PRIVATE Json.cpp CsvTable.cpp MeasurementSetFile.cpp TrainingSetFile.cpp
  UniqueFileNames.cpp)
target_sources(mensura_core PRIVATE ModelFile.cpp MeasurementTargetsFile.cpp
  PredictionParametersJson.cpp PlausibilityJson.cpp PredictionReport.cpp) # pipeline
