# Fuzzing the input readers (issue 8). Two builds use this folder:
#  - `--preset fuzz` (MENSURA_FUZZ=ON, clang): one libFuzzer executable fuzz-<name> per target,
#    with ASan and UBSan, all built by the target `fuzzers` and run by tools/fuzz.sh;
#  - the normal test build: FuzzReplayTest feeds every seed file and every regression input in
#    corpus/<name>/ to its target without libFuzzer, so fixed defects stay fixed under gcc.
# The seed folders of each target are listed once, here, and written to
# ${CMAKE_CURRENT_BINARY_DIR}/seeds/<name>.txt (one folder a line) for the script and the test.

set(fuzz_data "${PROJECT_SOURCE_DIR}/tests/data")
set(fuzz_sources "")

if(MENSURA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MENSURA_FUZZ needs clang (libFuzzer): configure with --preset fuzz")
  endif()
  # Coverage instrumentation and the sanitizers for the code under test, with assertions on
  # (the preset is RelWithDebInfo, which defines NDEBUG) and bounds-checked standard containers.
  set(fuzz_checks -fsanitize=address,undefined -fno-sanitize-recover=undefined
                  -fno-omit-frame-pointer -UNDEBUG -D_GLIBCXX_ASSERTIONS)
  target_compile_options(mensura_core PRIVATE -fsanitize=fuzzer-no-link ${fuzz_checks})
  target_link_options(mensura_core INTERFACE -fsanitize=address,undefined)

  add_library(mensura_fuzz_support STATIC FuzzSupport.cpp SeedModel.cpp)
  target_link_libraries(mensura_fuzz_support PUBLIC mensura_core ZLIB::ZLIB
                                             PRIVATE mensura_warnings)
  target_compile_definitions(mensura_fuzz_support PRIVATE MENSURA_TEST_DATA_DIR="${fuzz_data}")
  target_include_directories(mensura_fuzz_support PUBLIC "${PROJECT_SOURCE_DIR}")
  target_compile_options(mensura_fuzz_support PRIVATE -fsanitize=fuzzer-no-link ${fuzz_checks})
  add_custom_target(fuzzers)

  # Seeds that are build products (a trained model), written to generated/<target>/.
  add_executable(fuzz-make-seeds MakeSeeds.cpp)
  target_link_libraries(fuzz-make-seeds PRIVATE mensura_fuzz_support mensura_warnings)
  target_compile_options(fuzz-make-seeds PRIVATE ${fuzz_checks})
  set(model_seed "${CMAKE_CURRENT_BINARY_DIR}/generated/model/cylinders.mensura-model")
  add_custom_command(OUTPUT "${model_seed}"
    COMMAND fuzz-make-seeds "${CMAKE_CURRENT_BINARY_DIR}/generated/model"
    DEPENDS fuzz-make-seeds "${fuzz_data}/sets/cylinders/manifest.json"
    COMMENT "Training the seed model of fuzz-model")
  add_custom_target(fuzz-seeds DEPENDS "${model_seed}")
  add_dependencies(fuzzers fuzz-seeds)
endif()

# mensura_add_fuzz_target(<name> SOURCE <file> SEEDS <folders under tests/data...> [GENERATED])
# corpus/<name>/ (regression inputs) is always a seed folder too; GENERATED adds generated/<name>/
# (fuzz build only; FuzzReplayTest makes those seeds itself); dict/<name>.dict, if present, is
# the libFuzzer dictionary.
function(mensura_add_fuzz_target name)
  cmake_parse_arguments(ARG "GENERATED" "SOURCE" "SEEDS" ${ARGN})
  list(TRANSFORM ARG_SEEDS PREPEND "${fuzz_data}/")
  list(APPEND ARG_SEEDS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  if(ARG_GENERATED AND MENSURA_FUZZ)
    list(APPEND ARG_SEEDS "${CMAKE_CURRENT_BINARY_DIR}/generated/${name}")
  endif()
  list(JOIN ARG_SEEDS "\n" lines)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/seeds/${name}.txt" "${lines}\n")
  set(fuzz_sources ${fuzz_sources} ${ARG_SOURCE} PARENT_SCOPE)

  if(MENSURA_FUZZ)
    add_executable(fuzz-${name} ${ARG_SOURCE})
    target_link_libraries(fuzz-${name} PRIVATE mensura_fuzz_support mensura_warnings)
    target_compile_definitions(fuzz-${name} PRIVATE MENSURA_LIBFUZZER
                                                    MENSURA_TEST_DATA_DIR="${fuzz_data}")
    target_compile_options(fuzz-${name} PRIVATE -fsanitize=fuzzer ${fuzz_checks})
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    add_dependencies(fuzzers fuzz-${name})
  endif()
endfunction()

mensura_add_fuzz_target(obj SOURCE FuzzObj.cpp SEEDS mesh sets)
mensura_add_fuzz_target(ply SOURCE FuzzPly.cpp SEEDS mesh sets)
mensura_add_fuzz_target(off-stl SOURCE FuzzOffStl.cpp SEEDS mesh)
mensura_add_fuzz_target(manifest SOURCE FuzzTrainingSetManifest.cpp SEEDS sets)
mensura_add_fuzz_target(json SOURCE FuzzJson.cpp SEEDS sets)
mensura_add_fuzz_target(csv SOURCE FuzzCsv.cpp SEEDS)
mensura_add_fuzz_target(model SOURCE FuzzModelFile.cpp SEEDS GENERATED)

if(COMMAND mensura_add_test)
  mensura_add_test(FuzzReplayTest
    SOURCES FuzzReplayTest.cpp FuzzSupport.cpp SeedModel.cpp ${fuzz_sources}
    LIBRARIES ZLIB::ZLIB)
  target_compile_definitions(FuzzReplayTest PRIVATE
    MENSURA_FUZZ_SEED_LISTS="${CMAKE_CURRENT_BINARY_DIR}/seeds"
    MENSURA_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
endif()

# In the asan build: leak checking is really on (the preset's ASAN_OPTIONS/LSAN_OPTIONS, with
# tests/lsan.supp) when a program that leaks on purpose is reported.
if(COMMAND mensura_add_test AND MENSURA_SANITIZE)
  add_executable(leak-canary LeakCanary.cpp)
  add_test(NAME LeakCheckIsOn COMMAND leak-canary)
  set_tests_properties(LeakCheckIsOn PROPERTIES
    PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks.*4321 byte"
    # An abort is a failure to CTest whatever the output says; exit with LSan's code instead.
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0")
  # The same through the window tests' command line (xvfb-run, Mesa preloaded before libasan's
  # scan): their leak checking is on too.
  if(MENSURA_GUI_TEST_PRELOAD)
    mensura_xvfb_run(xvfb)
    add_test(NAME LeakCheckIsOnInWindowTests COMMAND ${xvfb} $<TARGET_FILE:leak-canary>)
    set_tests_properties(LeakCheckIsOnInWindowTests PROPERTIES
      PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks.*4321 byte"
      RUN_SERIAL ON
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0")
  endif()
endif()
