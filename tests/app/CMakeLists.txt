# Tests of app/: they run the real binaries (MENSURA_CLI), so build those first.
mensura_add_test(MeasureCommandTest SOURCES MeasureCommandTest.cpp CliRun.h)
add_dependencies(MeasureCommandTest mensura-cli)
mensura_add_test(PredictCommandTest SOURCES PredictCommandTest.cpp)
add_dependencies(PredictCommandTest mensura-cli)
mensura_add_test(EvalCommandTest SOURCES EvalCommandTest.cpp)
add_dependencies(EvalCommandTest mensura-cli)
mensura_add_test(ManikinsCommandTest SOURCES ManikinsCommandTest.cpp CliRun.h)
add_dependencies(ManikinsCommandTest mensura-cli)
mensura_add_test(ProgressLineTest SOURCES ProgressLineTest.cpp ../../app/mensura-cli/ProgressLine.cpp
                 TIMEOUT 1200)
add_dependencies(ProgressLineTest mensura-cli)
mensura_add_test(ConvertCommandTest SOURCES ConvertCommandTest.cpp AssimpInfo.h)
add_dependencies(ConvertCommandTest mensura-cli)
