# Runs GENERATOR OUT and fails unless every file of the committed set COMMITTED is byte for
# byte what the generator wrote, and it wrote no other file.
execute_process(COMMAND ${GENERATOR} ${OUT} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${GENERATOR} ${OUT} failed (${status})")
endif()
file(GLOB_RECURSE committed RELATIVE ${COMMITTED} ${COMMITTED}/*)
file(GLOB_RECURSE written RELATIVE ${OUT} ${OUT}/*)
list(SORT committed)
list(SORT written)
if(NOT committed STREQUAL written)
  message(FATAL_ERROR "the generator writes ${written}; ${COMMITTED} holds ${committed}")
endif()
foreach(f IN LISTS committed)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${COMMITTED}/${f} ${OUT}/${f}
                  RESULT_VARIABLE differs)
  if(differs)
    message(FATAL_ERROR "${COMMITTED}/${f} differs from what the generator writes; regenerate "
                        "it with: make-cylinder-set tests/data/sets/cylinders")
  endif()
endforeach()
