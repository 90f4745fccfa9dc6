mensura_add_test(JsonTest SOURCES JsonTest.cpp)
