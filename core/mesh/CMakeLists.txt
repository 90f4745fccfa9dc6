target_sources(mensura_core PRIVATE)
target_sources(mensura_core PRIVATE MeshTopology.cpp AnalyticShapes.cpp)
