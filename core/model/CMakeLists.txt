target_sources(mensura_core PRIVATE FeatureAnalysis.cpp MeasurementInference.cpp Roughness.cpp
  ShapeSpace.cpp Training.cpp)
