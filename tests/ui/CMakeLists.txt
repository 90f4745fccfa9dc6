# Tests of ui/. The ones with windows need an X display and run under xvfb-run (GUI).
mensura_add_test(ViewportTest SOURCES ViewportTest.cpp LIBRARIES mensura_ui GUI)
mensura_add_test(PredictionWorkerTest SOURCES PredictionWorkerTest.cpp TestPopulation.h LIBRARIES mensura_ui)
mensura_add_test(DesignTest SOURCES DesignTest.cpp LIBRARIES mensura_ui)
mensura_add_test(DesignSessionTest SOURCES DesignSessionTest.cpp TestPopulation.h LIBRARIES mensura_ui)
mensura_add_test(MainWindowTest SOURCES MainWindowTest.cpp TestPopulation.h LIBRARIES mensura_ui GUI TIMEOUT 300)
mensura_add_test(RecoveryFileTest SOURCES RecoveryFileTest.cpp TestPopulation.h LIBRARIES mensura_ui GUI)
mensura_add_test(ModelLoaderTest SOURCES ModelLoaderTest.cpp LIBRARIES mensura_ui)
