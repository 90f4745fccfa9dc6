# Tests of ui/. The ones with windows need an X display and run under xvfb-run (GUI).
mensura_add_test(ViewportTest SOURCES ViewportTest.cpp LIBRARIES mensura_ui GUI)
mensura_add_test(PredictionWorkerTest SOURCES PredictionWorkerTest.cpp TestPopulation.h LIBRARIES mensura_ui)
mensura_add_test(DesignTest SOURCES DesignTest.cpp LIBRARIES mensura_ui)
mensura_add_test(DesignSessionTest SOURCES DesignSessionTest.cpp TestPopulation.h LoadedTestModel.h LIBRARIES mensura_ui)
mensura_add_test(MainWindowTest SOURCES MainWindowTest.cpp TestPopulation.h LoadedTestModel.h LIBRARIES mensura_ui GUI TIMEOUT 300)
mensura_add_test(RecoveryFileTest SOURCES RecoveryFileTest.cpp TestPopulation.h LIBRARIES mensura_ui GUI)
mensura_add_test(ModelLoaderTest SOURCES ModelLoaderTest.cpp LIBRARIES mensura_ui)
mensura_add_test(BodyViewTest SOURCES BodyViewTest.cpp TestPopulation.h LoadedTestModel.h LIBRARIES mensura_ui GUI)
mensura_add_test(DesignFilesTest SOURCES DesignFilesTest.cpp TestPopulation.h LoadedTestModel.h LIBRARIES mensura_ui GUI)
mensura_add_test(AutomationTest SOURCES AutomationTest.cpp TestPopulation.h LIBRARIES mensura_ui GUI TIMEOUT 300)
mensura_add_test(PopulationChoiceTest SOURCES PopulationChoiceTest.cpp LIBRARIES mensura_ui GUI)
mensura_add_test(DisplayValueTest SOURCES DisplayValueTest.cpp LIBRARIES mensura_ui)
mensura_add_test(OpenTargetTest SOURCES OpenTargetTest.cpp LIBRARIES mensura_ui)
mensura_add_test(DropOpenerTest SOURCES DropOpenerTest.cpp TestPopulation.h TestWindow.h LIBRARIES mensura_ui GUI)
mensura_add_test(LoadingPanelTest SOURCES LoadingPanelTest.cpp TestPopulation.h TestWindow.h LIBRARIES mensura_ui GUI)
mensura_add_test(ExportDialogTest SOURCES ExportDialogTest.cpp TestPopulation.h TestWindow.h ../app/AssimpInfo.h
                 LIBRARIES mensura_ui TinyGLTF::TinyGLTF GUI)
# `mensura FILE` with a file it cannot open: one line saying what it opens (before any window).
add_test(NAME MensuraFileArgumentTest COMMAND $<TARGET_FILE:mensura> /nowhere/notes.txt)
set_tests_properties(MensuraFileArgumentTest PROPERTIES PASS_REGULAR_EXPRESSION
  "^mensura: /nowhere/notes.txt: not a design, a model, a training-set folder or a mesh\n$")
mensura_add_test(ParametersPanelTest SOURCES ParametersPanelTest.cpp TestPopulation.h LIBRARIES mensura_ui)
add_dependencies(ParametersPanelTest mensura-cli)
