target_sources(mensura_core PRIVATE FeatureAnalysis.cpp FeatureAnalysisShape.cpp
  MeasurementInference.cpp Plausibility.cpp Roughness.cpp ScaledBasis.cpp ShapeSpace.cpp
  Training.cpp BoundaryManikins.cpp TargetContradictions.cpp TargetRange.cpp
  LandmarkTriangles.cpp BodyMeasurements.cpp)
