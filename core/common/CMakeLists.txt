target_sources(mensura_core PRIVATE InputError.cpp ParallelFor.cpp)
