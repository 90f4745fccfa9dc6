target_sources(mensura_core PRIVATE
  Protocol.cpp MeasurementGaussian.cpp SubjectSplit.cpp AnsurSample.cpp
  RbfBiasWhiteKernel.cpp SharedGplvm.cpp SgplvmBodyPredictor.cpp
  ErrorStatistics.cpp CompositePartErrors.cpp SurfaceDistance.cpp ShapeSpaceCheck.cpp
  MethodSuite.cpp EvaluationResult.cpp Evaluation.cpp SmallTrainingSet.cpp
  JsonReport.cpp MarkdownReport.cpp ManikinFamily.cpp)
