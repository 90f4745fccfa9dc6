# Tests mirror the source tree: tests/core/io/ObjFileTest.cpp tests core/io/ObjFile.cpp.
# Every test is a Qt Test executable registered with CTest. Core tests need no display
# (QTEST_APPLESS_MAIN); GUI tests wrap themselves in xvfb-run.

set(MENSURA_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
# ../shared/data beside the checkout: MakeHuman and ANSUR II. Tests skip with a message if absent.
get_filename_component(MENSURA_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# Under ASan, Mesa unloads its llvmpipe driver (swrast_dri.so) when the last GL context goes,
# before LeakSanitizer scans: the driver's globals are unmapped, so memory they still point to
# is reported as leaked from "<unknown module>", which no suppression can name. Preloading the
# driver keeps it mapped to the end, and those reports vanish (libasan must come first in
# LD_PRELOAD). Where the driver is not found, the window tests run without leak checking.
set(MENSURA_GUI_TEST_PRELOAD "")
if(MENSURA_SANITIZE)
  find_file(MENSURA_MESA_SWRAST swrast_dri.so
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri NO_DEFAULT_PATH)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE MENSURA_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(MENSURA_MESA_SWRAST AND EXISTS "${MENSURA_LIBASAN}")
    set(MENSURA_GUI_TEST_PRELOAD env "LD_PRELOAD=${MENSURA_LIBASAN}:${MENSURA_MESA_SWRAST}")
  else()
    message(STATUS "Mesa's swrast_dri.so or libasan.so not found: window tests run without leak checking")
  endif()
endif()

# mensura_xvfb_run(<out>): the xvfb-run command line for one window test. Each gets its own
# first display number (600, 601, ...), so none takes a display whose Xvfb is still shutting
# down, and Xvfb's own messages go to Testing/Temporary/xvfb-N.log. Far above 99, where a plain
# `xvfb-run -a` starts counting: one run by hand beside the suite (a screenshot, the latency
# probe) took 103 while it was free, and BodySceneTest then found "Server is already active
# for display 103".
function(mensura_xvfb_run out)
  get_property(display GLOBAL PROPERTY MENSURA_NEXT_TEST_DISPLAY)
  if(NOT display)
    set(display 600)
  endif()
  math(EXPR next "${display} + 1")
  set_property(GLOBAL PROPERTY MENSURA_NEXT_TEST_DISPLAY ${next})
  set(log "${PROJECT_BINARY_DIR}/Testing/Temporary/xvfb-${display}.log")
  set(${out} xvfb-run -a -n ${display} -e ${log} -s "-screen 0 1280x800x24"
      ${MENSURA_GUI_TEST_PRELOAD} PARENT_SCOPE)
endfunction()

set(MENSURA_TEST_DEFINITIONS
  MENSURA_TEST_DATA_DIR="${MENSURA_TEST_DATA_DIR}"
  MENSURA_SHARED_DATA_DIR="${MENSURA_SHARED_DATA_DIR}"
  MENSURA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MENSURA_CLI="$<TARGET_FILE:mensura-cli>")

# mensura_test_headers(<out>): the target whose precompiled header the tests of this folder
# reuse, made with the folder's first test: Qt Test, Eigen and the standard library, whose
# parsing was about 10 s of each test's compile. One per folder, because Qt Test defines the
# folder of each target (QT_TESTCASE_BUILDDIR, _SOURCEDIR) and GCC refuses a header
# precompiled under other values.
function(mensura_test_headers out)
  file(RELATIVE_PATH folder "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}")
  string(MAKE_C_IDENTIFIER "${folder}" id)
  set(target mensura_test_headers_${id})
  if(NOT TARGET ${target})
    add_executable(${target} "${PROJECT_SOURCE_DIR}/tests/pch/TestHeaders.cpp")
    target_link_libraries(${target} PRIVATE mensura_core mensura_warnings Qt6::Test)
    target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}")
    target_compile_definitions(${target} PRIVATE ${MENSURA_TEST_DEFINITIONS})
    target_precompile_headers(${target} PRIVATE
      <QtTest> <QTemporaryDir> <Eigen/Core> <Eigen/Geometry> <Eigen/SparseCore>
      <algorithm> <cmath> <filesystem> <fstream> <functional> <map> <memory> <optional>
      <random> <set> <sstream> <string> <vector>)
  endif()
  set(${out} ${target} PARENT_SCOPE)
endfunction()

# mensura_add_test(<name> SOURCES <files...> [LIBRARIES <libs...>] [LABELS <labels...>] [GUI])
function(mensura_add_test name)
  cmake_parse_arguments(ARG "GUI" "TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE mensura_core mensura_warnings Qt6::Test ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_definitions(${name} PRIVATE ${MENSURA_TEST_DEFINITIONS})
  # Qt Widgets and VTK bring defines of their own (QT_WIDGETS_LIB changes what <QtTest> holds).
  if(NOT ARG_GUI AND NOT "mensura_ui" IN_LIST ARG_LIBRARIES
     AND NOT "mensura_render" IN_LIST ARG_LIBRARIES)
    mensura_test_headers(headers)
    target_precompile_headers(${name} REUSE_FROM ${headers})
  endif()
  if(ARG_GUI)
    mensura_xvfb_run(xvfb)
    add_test(NAME ${name} COMMAND ${xvfb} $<TARGET_FILE:${name}>)
    # Window tests run alone. Two `xvfb-run -a` starting together can pick the same free
    # display and one aborts ("bad X server connection"); and under ASan BodySceneTest lost
    # its X connection mid-test in 2 of 3 full runs on 2026-12-17 while taking turns only with
    # the other window tests, each time as EvalCommandTest ended beside it, never alone (cause
    # not found; see the Xvfb logs if it recurs).
    set_tests_properties(${name} PROPERTIES RUN_SERIAL ON)
    if(MENSURA_SANITIZE AND NOT MENSURA_GUI_TEST_PRELOAD)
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
add_subdirectory(packaging)
add_subdirectory(docs)
if(MENSURA_BUILD_GUI)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
if(NOT MENSURA_FUZZ) # with MENSURA_FUZZ the top level adds tests/fuzz (the replay test included)
  add_subdirectory(fuzz)
endif()
