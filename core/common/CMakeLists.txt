target_sources(mensura_core PRIVATE ChiSquared.cpp InputError.cpp MixedPrecision.cpp ParallelFor.cpp
  ThreadCpuTime.cpp ProgressEstimate.cpp SampleQuantile.cpp LengthUnit.cpp)
