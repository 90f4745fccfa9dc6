target_sources(mensura_core PRIVATE MeasurementDefinition.cpp MeasurementDefect.cpp)
target_sources(mensura_core PRIVATE
  Measurer.cpp Geodesic.cpp PlaneSlice.cpp ConvexHull2D.cpp Circumference.cpp Height.cpp
  SegmentGradient.cpp SyntheticMeasurementSet.cpp EnclosedVolume.cpp)
