mensura_add_test(MeasurerTest SOURCES MeasurerTest.cpp)
