# Runs one command of a CLI test (mensura_cli_test in tests/app/CMakeLists.txt) and checks it:
#   cmake -DCOMMAND=<program;args...> -DEXIT=<code> [-DREGEXP=<re>] [-DABSENT=<paths>]
#         [-DEXISTS=<paths>] [-DREQUIRES=<paths>] [-DENV=<NAME=VALUE;...>] [-DTIMEOUT=<s>]
#         -P RunCli.cmake
# Passes when the program ends by itself (no signal, no timeout) with exit code EXIT, its stdout
# and stderr together match REGEXP, no path of ABSENT exists and every path of EXISTS does.
# A path of REQUIRES that is missing (the shared data) skips the test (exit code 77).
cmake_minimum_required(VERSION 3.25)

foreach(path IN LISTS REQUIRES)
  if(NOT EXISTS "${path}")
    message("skipped: ${path} is absent")
    cmake_language(EXIT 77)
  endif()
endforeach()
if(NOT TIMEOUT)
  set(TIMEOUT 60)
endif()
set(environment "")
if(ENV)
  set(environment ${CMAKE_COMMAND} -E env ${ENV})
endif()

string(REPLACE "\\;" ";" shown "${COMMAND}")
list(JOIN COMMAND " " shown)
message("running: ${shown}")
execute_process(COMMAND ${environment} ${COMMAND}
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${TIMEOUT})
message("exit: ${result}\n--- stdout ---\n${out}--- stderr ---\n${err}--------------")

set(failures "")
if(NOT result MATCHES "^[0-9]+$")
  list(APPEND failures "it did not exit by itself: ${result}") # a signal, or the timeout
elseif(NOT result EQUAL EXIT)
  list(APPEND failures "exit code ${result}, expected ${EXIT}")
endif()
if(DEFINED REGEXP AND NOT "${out}${err}" MATCHES "${REGEXP}")
  list(APPEND failures "the output does not match: ${REGEXP}")
endif()
foreach(path IN LISTS ABSENT)
  if(EXISTS "${path}" OR IS_SYMLINK "${path}")
    list(APPEND failures "${path} exists, and must not")
  endif()
endforeach()
foreach(path IN LISTS EXISTS)
  if(NOT EXISTS "${path}")
    list(APPEND failures "${path} does not exist")
  endif()
endforeach()
if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "FAILED:\n  ${text}")
endif()
