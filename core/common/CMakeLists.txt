target_sources(mensura_core PRIVATE InputError.cpp MixedPrecision.cpp ParallelFor.cpp ThreadCpuTime.cpp)
