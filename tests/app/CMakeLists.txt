# Tests of app/: they run the real binaries (MENSURA_CLI), so build those first.
mensura_add_test(MeasureCommandTest SOURCES MeasureCommandTest.cpp CliRun.h)
add_dependencies(MeasureCommandTest mensura-cli)
mensura_add_test(PredictCommandTest SOURCES PredictCommandTest.cpp)
add_dependencies(PredictCommandTest mensura-cli)
mensura_add_test(BenchRealTest SOURCES BenchRealTest.cpp CliRun.h)
add_dependencies(BenchRealTest mensura-cli)
mensura_add_test(BenchMassTest SOURCES BenchMassTest.cpp CliRun.h)
add_dependencies(BenchMassTest mensura-cli)
mensura_add_test(SmallModelRealPeopleTest SOURCES SmallModelRealPeopleTest.cpp CliRun.h LABELS heavy)
add_dependencies(SmallModelRealPeopleTest mensura-cli)
mensura_add_test(EvalCommandTest SOURCES EvalCommandTest.cpp)
add_dependencies(EvalCommandTest mensura-cli)
mensura_add_test(ManikinsCommandTest SOURCES ManikinsCommandTest.cpp CliRun.h)
add_dependencies(ManikinsCommandTest mensura-cli)
mensura_add_test(ProgressLineTest SOURCES ProgressLineTest.cpp ../../app/mensura-cli/ProgressLine.cpp
                 TIMEOUT 1200)
add_dependencies(ProgressLineTest mensura-cli)
mensura_add_test(ConvertCommandTest SOURCES ConvertCommandTest.cpp AssimpInfo.h)
add_dependencies(ConvertCommandTest mensura-cli)
mensura_add_test(MeasurementsCommandTest SOURCES MeasurementsCommandTest.cpp)
add_dependencies(MeasurementsCommandTest mensura-cli)
mensura_add_test(CommandLineTest SOURCES CommandLineTest.cpp)
add_dependencies(CommandLineTest mensura-cli)

# ---- One-line tests of the real binaries, F3D style --------------------------------------------
# mensura_cli_test(<name> ARGS <arguments...> [REGEXP <re>] [WILL_FAIL] [EXIT <code>]
#                  [PROGRAM <target>] [DISPLAY] [ENV <NAME=VALUE...>] [ABSENT <paths...>]
#                  [EXISTS <paths...>] [REQUIRES <paths...>] [TIMEOUT <seconds>])
# Runs <program> (mensura-cli unless PROGRAM names another target) with ARGS and passes when it
# exits by itself with code 0, or with WILL_FAIL code 1 (EXIT sets another, e.g. 2 for bad
# usage), its stdout and stderr match REGEXP, no ABSENT path exists and every EXISTS path does.
# A hang or a crash fails it (TIMEOUT, default 60 s). DISPLAY runs it under xvfb-run; a missing
# REQUIRES path (the shared data) skips it. Every test may use the fixtures of
# tests/app/HostileFixtures.cmake in ${MENSURA_CLI_WORK}; tests/app/RunCli.cmake checks.
set(MENSURA_CLI_WORK "${CMAKE_CURRENT_BINARY_DIR}/cli-work")
set(MENSURA_HOSTILE "${MENSURA_TEST_DATA_DIR}/hostile")
add_test(NAME cli-fixtures COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:mensura-cli>
  -DWORK=${MENSURA_CLI_WORK} -DDATA=${MENSURA_TEST_DATA_DIR} -DSHARED=${MENSURA_SHARED_DATA_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/HostileFixtures.cmake)
set_tests_properties(cli-fixtures PROPERTIES FIXTURES_SETUP cli LABELS cli)

function(mensura_cli_test name)
  cmake_parse_arguments(ARG "WILL_FAIL;DISPLAY" "REGEXP;EXIT;PROGRAM;TIMEOUT"
                        "ARGS;ENV;ABSENT;EXISTS;REQUIRES" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mensura_cli_test(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_PROGRAM)
    set(ARG_PROGRAM mensura-cli)
  endif()
  if(NOT DEFINED ARG_EXIT)
    set(ARG_EXIT 0)
    if(ARG_WILL_FAIL)
      set(ARG_EXIT 1)
    endif()
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  set(command "$<TARGET_FILE:${ARG_PROGRAM}>" ${ARG_ARGS})
  # The settings go to a script of their own, in bracket arguments: no quoting or ';' trouble.
  set(script "${CMAKE_CURRENT_BINARY_DIR}/cli-tests/${name}.cmake")
  set(content "set(COMMAND [==[${command}]==])\nset(EXIT ${ARG_EXIT})\n")
  string(APPEND content "set(TIMEOUT ${ARG_TIMEOUT})\n")
  foreach(var ENV ABSENT EXISTS REQUIRES)
    if(ARG_${var})
      string(APPEND content "set(${var} [==[${ARG_${var}}]==])\n")
    endif()
  endforeach()
  if(DEFINED ARG_REGEXP)
    string(APPEND content "set(REGEXP [==[${ARG_REGEXP}]==])\n")
  endif()
  string(APPEND content "include([==[${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake]==])\n")
  file(GENERATE OUTPUT "${script}" CONTENT "${content}")
  set(runner ${CMAKE_COMMAND} -P "${script}")
  if(ARG_DISPLAY)
    mensura_xvfb_run(xvfb)
    set(runner ${xvfb} ${runner})
  endif()
  add_test(NAME cli-${name} COMMAND ${runner})
  set_tests_properties(cli-${name} PROPERTIES FIXTURES_REQUIRED cli LABELS cli
                       SKIP_RETURN_CODE 77)
  math(EXPR limit "${ARG_TIMEOUT} + 30") # RunCli.cmake reports a hang first
  set_tests_properties(cli-${name} PROPERTIES TIMEOUT ${limit})
  if(ARG_DISPLAY)
    set_tests_properties(cli-${name} PROPERTIES RUN_SERIAL ON)
  endif()
endfunction()

include(HostileInputTests.cmake)
