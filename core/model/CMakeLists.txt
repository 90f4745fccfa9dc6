target_sources(mensura_core PRIVATE FeatureAnalysis.cpp MeasurementInference.cpp Roughness.cpp
  ScaledBasis.cpp ShapeSpace.cpp Training.cpp)
