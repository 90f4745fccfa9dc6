target_sources(mensura_core PRIVATE)
target_sources(mensura_core PRIVATE Json.cpp CsvTable.cpp MeasurementSetFile.cpp)
