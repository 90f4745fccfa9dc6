target_sources(mensura_core PRIVATE MassEnergy.cpp MeasurementEnergy.cpp Minimiser.cpp FoldRepair.cpp GirthScaling.cpp PredictionParameterTable.cpp Predictor.cpp
  ShapeSpaceFit.cpp SmoothnessEnergy.cpp SmoothnessSolver.cpp VertexFit.cpp)
