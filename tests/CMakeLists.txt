# Tests mirror the source tree: tests/core/io/ObjFileTest.cpp tests core/io/ObjFile.cpp.
# Every test is a Qt Test executable registered with CTest. Core tests need no display
# (QTEST_APPLESS_MAIN); GUI tests wrap themselves in xvfb-run.

set(MENSURA_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
# ../shared/data beside the checkout: MakeHuman and ANSUR II. Tests skip with a message if absent.
get_filename_component(MENSURA_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# mensura_add_test(<name> SOURCES <files...> [LIBRARIES <libs...>] [LABELS <labels...>] [GUI])
function(mensura_add_test name)
  cmake_parse_arguments(ARG "GUI" "TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE mensura_core mensura_warnings Qt6::Test ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_definitions(${name} PRIVATE
    MENSURA_TEST_DATA_DIR="${MENSURA_TEST_DATA_DIR}"
    MENSURA_SHARED_DATA_DIR="${MENSURA_SHARED_DATA_DIR}"
    MENSURA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MENSURA_CLI="$<TARGET_FILE:mensura-cli>")
  if(ARG_GUI)
    add_test(NAME ${name}
      COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${name}>)
    # Two `xvfb-run -a` starting together can pick the same free display and one aborts
    # ("bad X server connection"), so the GUI tests take turns.
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK xvfb)
    # Under ASan, Mesa's llvmpipe driver is unloaded before LeakSanitizer reports, so its
    # allocations show as "<unknown module>" and no suppression can name them: leak checking
    # is off for the tests that open a window (it stays on for all the others).
    if(MENSURA_SANITIZE)
      set_tests_properties(${name} PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
    endif()
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
  if(ARG_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(app)
if(MENSURA_BUILD_GUI)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
if(NOT MENSURA_FUZZ) # with MENSURA_FUZZ the top level adds tests/fuzz (the replay test included)
  add_subdirectory(fuzz)
endif()
