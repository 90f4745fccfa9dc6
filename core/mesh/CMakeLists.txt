target_sources(mensura_core PRIVATE MeshValidation.cpp)
target_sources(mensura_core PRIVATE MeshTopology.cpp AnalyticShapes.cpp MeshIntersections.cpp VertexNormals.cpp)
