# Tests of render/. The ones that draw need an X display and run under xvfb-run (GUI).
mensura_add_test(ColourMapsTest SOURCES ColourMapsTest.cpp LIBRARIES mensura_render)
mensura_add_test(CameraViewsTest SOURCES CameraViewsTest.cpp LIBRARIES mensura_render)
mensura_add_test(MeasurementOverlayTest SOURCES MeasurementOverlayTest.cpp LIBRARIES mensura_render)
mensura_add_test(SurfaceDifferenceTest SOURCES SurfaceDifferenceTest.cpp LIBRARIES mensura_render)
mensura_add_test(SnapshotTest SOURCES SnapshotTest.cpp LIBRARIES mensura_render)
mensura_add_test(BodySceneTest SOURCES BodySceneTest.cpp LIBRARIES mensura_render GUI)

# ---- Image baselines, the F3D way: the real binaries draw, and the picture is compared ----------
# Each test writes image-baselines/NAME.png in this build folder and compares it with
# tests/data/baselines/NAME.png (tools/update-image-baselines.sh takes new ones from here).
add_executable(compare-images compare-images.cpp)
target_link_libraries(compare-images PRIVATE Qt6::Gui mensura_warnings)
set(MENSURA_PICTURES "${CMAKE_CURRENT_BINARY_DIR}/image-baselines")
set(cylinders "${MENSURA_TEST_DATA_DIR}/sets/cylinders")
function(mensura_image_test name)
  cmake_parse_arguments(ARG "" "" "COMMAND;SETUP" ${ARGN})
  mensura_xvfb_run(xvfb)
  set(args -DCOMPARE=$<TARGET_FILE:compare-images> -DACTUAL=${MENSURA_PICTURES}/${name}.png
      -DBASELINE=${MENSURA_TEST_DATA_DIR}/baselines/${name}.png)
  string(REPLACE ";" "\\;" command "${xvfb};${ARG_COMMAND}")
  list(APPEND args "-DCOMMAND=${command}")
  if(ARG_SETUP)
    string(REPLACE ";" "\\;" setup "${ARG_SETUP}")
    list(APPEND args "-DSETUP=${setup}")
  endif()
  add_test(NAME image-${name} COMMAND ${CMAKE_COMMAND} ${args}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/ImageBaselineTest.cmake)
  set_tests_properties(image-${name} PROPERTIES RUN_SERIAL ON LABELS image
    ENVIRONMENT "XDG_CONFIG_HOME=${MENSURA_PICTURES}/config;XDG_CACHE_HOME=${MENSURA_PICTURES}/cache")
endfunction()
file(MAKE_DIRECTORY ${MENSURA_PICTURES})

mensura_image_test(render-cylinder COMMAND $<TARGET_FILE:mensura-cli> render
  --mesh ${cylinders}/subjects/c2.ply --set ${cylinders} --overlays --view front,side
  --size 160x240 --out ${MENSURA_PICTURES}/render-cylinder.png)
mensura_image_test(render-synthetic-body
  SETUP $<TARGET_FILE:mensura-cli> synth --out ${MENSURA_PICTURES}/synth-1 --subjects 1
        --resolution low --seed 1 --quiet
  COMMAND $<TARGET_FILE:mensura-cli> render
  --mesh ${MENSURA_PICTURES}/synth-1/subjects/synth-00000.ply --set ${MENSURA_PICTURES}/synth-1
  --overlays --view front,side --size 160x240 --out ${MENSURA_PICTURES}/render-synthetic-body.png)
mensura_image_test(designer-cylinders COMMAND $<TARGET_FILE:mensura> --set ${cylinders}
  --size 900x600 --screenshot ${MENSURA_PICTURES}/designer-cylinders.png --quit)
