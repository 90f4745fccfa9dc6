// The designer's export (under xvfb-run): the dialog's choices per format (glTF fixes metres and
// Y up, STL has no normals or colours), remembered for next time; and the window's export of
// the body to glTF with its colour map, read back by tinygltf and by assimp with the body's
// counts and bounding box in metres.
#include "ui/ExportDialog.h"

#include "TestPopulation.h"
#include "TestWindow.h"
#include "tests/app/AssimpInfo.h"
#include "ui/BodyView.h"
#include "ui/DesignFiles.h"
#include "ui/MainWindow.h"
#include "ui/SurfaceFormat.h"

#include "core/io/MeshFile.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <tiny_gltf.h>

using namespace mensura;
using namespace mensura::ui;

class ExportDialogTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

public:
  static void initMain() {
    ui::setDefaultSurfaceFormat();
    QStandardPaths::setTestModeEnabled(true);
  }

private slots:
  void initTestCase() { QSettings().clear(); }

  void gltfFixesMetresAndYUp() {
    ExportDialog dialog(nullptr, true, true, "+z");
    dialog.setFile(dir_.filePath("a.glb"));
    const ExportChoice c = dialog.choice();
    QCOMPARE(c.options.unit, std::optional(LengthUnit::Metre));
    QCOMPARE(c.options.up, std::optional(ExportUp::Y));
    QVERIFY(c.options.normals);
    QVERIFY(c.colours);
    const auto boxes = dialog.findChildren<QComboBox*>();
    QCOMPARE(boxes.size(), 3); // format, unit, up
    QVERIFY(!boxes[1]->isEnabled() && !boxes[2]->isEnabled());
    QVERIFY(boxes[2]->itemText(0).contains("+z up")); // the set's own axis, named
    // MENSURA_EXPORT_DIALOG_SCREENSHOT=PNG saves the dialog as it looks, to look at.
    if (const QString shot = qEnvironmentVariable("MENSURA_EXPORT_DIALOG_SCREENSHOT"); !shot.isEmpty())
      QVERIFY(dialog.grab().save(shot));
  }

  void stlHasNoNormalsOrColours() {
    ExportDialog dialog(nullptr, true, true, "+y");
    dialog.setFile(dir_.filePath("a.stl"));
    dialog.setUnit(LengthUnit::Centimetre);
    const ExportChoice c = dialog.choice();
    QCOMPARE(c.options.unit, std::optional(LengthUnit::Centimetre));
    QVERIFY(!c.options.normals);
    QVERIFY(!c.colours);
  }

  void coloursNeedAColourMap() {
    ExportDialog dialog(nullptr, false, true, "+y");
    dialog.setFile(dir_.filePath("a.ply"));
    QVERIFY(!dialog.choice().colours);
  }

  void remembersTheLastChoices() {
    {
      ExportDialog dialog(nullptr, false, false, "+y");
      dialog.setFile(dir_.filePath("b.obj"));
      dialog.setUnit(LengthUnit::Centimetre);
      dialog.setUp(ExportUp::Z);
      dialog.accept();
    }
    ExportDialog again(nullptr, false, false, "+y");
    const ExportChoice c = again.choice();
    QVERIFY2(c.file.endsWith("body.obj"), qPrintable(c.file));
    QCOMPARE(c.options.unit, std::optional(LengthUnit::Centimetre));
    QCOMPARE(c.options.up, std::optional(ExportUp::Z));
  }

  // As a person does it: File > Export body with colours..., the dialog filled in, Export.
  // With MENSURA_BUILTIN_EXPORT=FILE.glb, the body is the built-in population's (trained on
  // the first run, about two minutes) with the README's tall-broad design, written to FILE.
  void theMenuExportsThroughTheDialog() {
    const QString builtIn = qEnvironmentVariable("MENSURA_BUILTIN_EXPORT");
    const auto window = test::shownWindow({1200, 800});
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    if (builtIn.isEmpty()) {
      window->session().setModel(prepareModel(test::testModel(), "test population"));
    } else {
      QSignalSpy ready(window.get(), &MainWindow::modelReady);
      window->openModelSource({ModelSource::Kind::BuiltIn, {}});
      QTRY_VERIFY_WITH_TIMEOUT(ready.count() == 1, 900000);
      QVERIFY(window->files().openDesign(QString(MENSURA_SOURCE_DIR) + "/resources/designs/tall-broad.json"));
    }
    QTRY_VERIFY_WITH_TIMEOUT(window->session().isFinal(), 60000);
    window->bodyView().setColourMap(ColourMap::DistanceToMean);
    const QString file = builtIn.isEmpty() ? dir_.filePath("menu.stl") : builtIn;
    QAction* action = nullptr;
    for (QAction* a : window->findChildren<QAction*>())
      if (a->text() == "Export body with &colours...") action = a;
    QVERIFY(action);
    bool filled = false;
    QTimer::singleShot(200, this, [&] {
      auto* dialog = qobject_cast<ExportDialog*>(QApplication::activeModalWidget());
      if (!dialog) return;
      dialog->setFile(file);
      if (builtIn.isEmpty()) {
        dialog->setUnit(LengthUnit::Centimetre);
        dialog->setUp(ExportUp::AsIs); // an earlier test left Z up as the remembered choice
      }
      filled = true;
      dialog->accept();
    });
    action->trigger();
    QVERIFY(filled);
    QVERIFY2(QFile::exists(file), qPrintable(window->lastError()));
    if (builtIn.isEmpty()) { // STL in cm: the body's height along the set's up (+y), in cm
      const TriangleMesh back = readMesh(file.toStdString());
      const Vertices& body = window->session().result()->result.vertices;
      const double want = (body.col(1).maxCoeff() - body.col(1).minCoeff()) / 10.0;
      const double got = back.vertices.col(1).maxCoeff() - back.vertices.col(1).minCoeff();
      QVERIFY2(std::abs(got - want) < 1e-4, qPrintable(QString("%1 vs %2").arg(got).arg(want)));
    }
    QTRY_VERIFY_WITH_TIMEOUT(window->session().worker().idle(), 20000);
  }

  void theWindowExportsGltfThatOthersRead() {
    const auto window = test::shownWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    window->session().setModel(prepareModel(test::testModel(), "test population"));
    const int stature = window->session().model().measurementSet.indexOf("stature");
    window->session().setTarget(stature, 1750.0);
    QTRY_VERIFY_WITH_TIMEOUT(window->session().isFinal(), 20000);
    window->bodyView().setColourMap(ColourMap::DistanceToMean);
    const QString file = dir_.filePath("designer.glb");
    QVERIFY2(window->files().exportBody(file, true), qPrintable(window->lastError()));

    const Vertices& body = window->session().result()->result.vertices;
    const Faces& faces = window->session().model().faces;
    tinygltf::TinyGLTF reader;
    tinygltf::Model model;
    std::string error, warning;
    QVERIFY2(reader.LoadBinaryFromFile(&model, &error, &warning, file.toStdString()), error.c_str());
    const tinygltf::Primitive& p = model.meshes.at(0).primitives.at(0);
    QVERIFY(p.attributes.count("COLOR_0") && p.attributes.count("NORMAL"));
    const tinygltf::Accessor& position = model.accessors.at(std::size_t(p.attributes.at("POSITION")));
    QCOMPARE(position.count, std::size_t(body.rows()));
    QCOMPARE(model.accessors.at(std::size_t(p.indices)).count, std::size_t(3 * faces.rows()));
    for (int k = 0; k < 3; ++k) { // the test set is Y up already: metres only
      QCOMPARE(position.minValues.at(std::size_t(k)), double(float(body.col(k).minCoeff() / 1000.0)));
      QCOMPARE(position.maxValues.at(std::size_t(k)), double(float(body.col(k).maxCoeff() / 1000.0)));
    }

    if (!test::haveAssimp()) QSKIP("assimp (assimp-utils) is not installed");
    const auto info = test::assimpInfo(file);
    QVERIFY2(info, qPrintable(file));
    qInfo("assimp info %s:\n%s", qPrintable(file), qPrintable(info->text.section("Memory", 1).section("Meshes:  (name)", 0, 0)));
    QCOMPARE(info->vertices, int(body.rows()));
    QCOMPARE(info->faces, int(faces.rows()));
    for (int k = 0; k < 3; ++k) {
      QVERIFY(std::abs(info->minimum[std::size_t(k)] - body.col(k).minCoeff() / 1000.0) < 1e-6);
      QVERIFY(std::abs(info->maximum[std::size_t(k)] - body.col(k).maxCoeff() / 1000.0) < 1e-6);
    }
    QTRY_VERIFY_WITH_TIMEOUT(window->session().worker().idle(), 20000);
  }
};

QTEST_MAIN(ExportDialogTest)
#include "ExportDialogTest.moc"
