mensura_add_test(JsonTest SOURCES JsonTest.cpp)
mensura_add_test(CsvTableTest SOURCES CsvTableTest.cpp)
