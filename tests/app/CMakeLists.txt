# Tests of app/: they run the real binaries (MENSURA_CLI), so build those first.
mensura_add_test(MeasureCommandTest SOURCES MeasureCommandTest.cpp)
add_dependencies(MeasureCommandTest mensura-cli)
