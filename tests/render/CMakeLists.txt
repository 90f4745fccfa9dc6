# Tests of render/. The ones that draw need an X display and run under xvfb-run (GUI).
mensura_add_test(ColorMapsTest SOURCES ColorMapsTest.cpp LIBRARIES mensura_render)
mensura_add_test(CameraViewsTest SOURCES CameraViewsTest.cpp LIBRARIES mensura_render)
mensura_add_test(MeasurementOverlayTest SOURCES MeasurementOverlayTest.cpp LIBRARIES mensura_render)
mensura_add_test(SurfaceDifferenceTest SOURCES SurfaceDifferenceTest.cpp LIBRARIES mensura_render)
mensura_add_test(SnapshotTest SOURCES SnapshotTest.cpp LIBRARIES mensura_render)
mensura_add_test(BodySceneTest SOURCES BodySceneTest.cpp LIBRARIES mensura_render GUI)
