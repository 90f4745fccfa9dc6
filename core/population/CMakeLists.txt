target_sources(mensura_core PRIVATE BodyMeasurements.cpp)
