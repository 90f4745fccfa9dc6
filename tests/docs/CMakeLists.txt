# The docs that promise commands run them: docs/worked-example.md, block by block.
if(MENSURA_BUILD_GUI)
  add_test(NAME WorkedExampleTest
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/worked-example-test.sh" $<TARGET_FILE:mensura-cli>
                   $<TARGET_FILE:mensura> "${PROJECT_SOURCE_DIR}")
  # It starts the designer under its own xvfb-run: alone, as the window tests run.
  set_tests_properties(WorkedExampleTest PROPERTIES RUN_SERIAL ON TIMEOUT 600)
  # Under ASan the designer it starts leaks in Mesa's llvmpipe, which unloads before
  # LeakSanitizer scans (see tests/CMakeLists.txt); the script's many programs cannot all take
  # the window tests' preload, so leaks are not checked here (every command is, elsewhere).
  if(MENSURA_SANITIZE)
    set_tests_properties(WorkedExampleTest PROPERTIES
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endif()
