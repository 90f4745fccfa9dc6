# One image baseline test: runs COMMAND (a ;-list; it writes ACTUAL), after SETUP when given,
# then compares ACTUAL with BASELINE by COMPARE (tests/render/compare-images.cpp). A missing
# baseline fails, saying how to make it: tools/update-image-baselines.sh copies the pictures
# of the last test run into tests/data/baselines.
foreach(step SETUP COMMAND)
  if(DEFINED ${step})
    execute_process(COMMAND ${${step}} RESULT_VARIABLE status OUTPUT_VARIABLE out
                    ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "${${step}} failed (${status}):\n${out}${err}")
    endif()
  endif()
endforeach()
if(NOT EXISTS ${BASELINE})
  message(FATAL_ERROR "no baseline ${BASELINE}; run the tests, look at ${ACTUAL}, then "
                      "tools/update-image-baselines.sh BUILD_DIR")
endif()
execute_process(COMMAND ${COMPARE} ${ACTUAL} ${BASELINE} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${ACTUAL} does not match ${BASELINE}")
endif()
