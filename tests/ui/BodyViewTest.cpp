// What the viewport shows, driven by the session without the main window (under xvfb-run): the
// newest body, overlays of the final one with the pinned errors, a reference colour map that
// needs a reference of the model's topology, and the highlight.
#include "ui/BodyView.h"

#include "LoadedTestModel.h"
#include "core/io/MeshFile.h"
#include "core/mesh/AnalyticShapes.h"
#include "ui/SurfaceFormat.h"
#include "ui/Viewport.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

namespace {
const LoadedModel& loaded() {
  return test::loadedTestModel();
}
} // namespace

class BodyViewTest : public QObject {
  Q_OBJECT
public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private:
  QTemporaryDir dir_;
  std::unique_ptr<Viewport> viewport_;
  std::unique_ptr<DesignSession> session_;
  std::unique_ptr<BodyView> body_;
  int waist_ = -1;

  void waitForFinal() {
    QTRY_VERIFY_WITH_TIMEOUT(session_->isFinal(), 20000);
    QCoreApplication::processEvents();
  }

private slots:
  void initTestCase() {
    viewport_ = std::make_unique<Viewport>();
    viewport_->resize(400, 500);
    viewport_->show();
    QVERIFY(QTest::qWaitForWindowExposed(viewport_.get()));
    session_ = std::make_unique<DesignSession>();
    body_ = std::make_unique<BodyView>(*session_, *viewport_);
    session_->setModel(loaded());
    waist_ = session_->model().measurementSet.indexOf("waist_circumference");
    waitForFinal();
  }
  void cleanupTestCase() {
    body_.reset();
    session_.reset();
    viewport_.reset();
  }

  void theSceneShowsTheFinalBodyWithItsOverlays() {
    session_->setTarget(waist_, session_->range(waist_).mean + session_->range(waist_).sd);
    waitForFinal();
    const render::BodyScene& scene = viewport_->scene();
    QCOMPARE(scene.vertices(), session_->result()->result.vertices);
    QCOMPARE(body_->shownJob(), session_->latestRequest());
    QCOMPARE(int(scene.overlays().size()), session_->count());
    for (const render::MeasurementOverlay& o : scene.overlays()) {
      const MeasurementOutcome& m = session_->result()->result.measurements[std::size_t(o.measurement)];
      QCOMPARE(o.errorMm.has_value(), o.measurement == waist_); // only pinned ones carry an error
      if (o.errorMm) QCOMPARE(*o.errorMm, m.achieved - m.target);
    }
  }

  void aReferenceIsNeededForTheReferenceMap() {
    body_->setColourMap(ColourMap::DistanceToMean);
    QSignalSpy failed(body_.get(), &BodyView::failed);
    body_->setColourMap(ColourMap::DistanceToReference);
    QCOMPARE(failed.count(), 1);
    QCOMPARE(body_->colourMap(), ColourMap::DistanceToMean); // the previous map stays
    QVERIFY(viewport_->scene().hasColourMap());
  }

  void aReferenceOfAnotherTopologyIsRefused() {
    const QString path = dir_.filePath("other.ply");
    writeMesh(path.toStdString(), cappedCylinder(100.0, 1000.0, 8, 4));
    QSignalSpy failed(body_.get(), &BodyView::failed);
    QVERIFY(!body_->loadReference(path));
    QCOMPARE(failed.count(), 1);
    const QString message = failed.at(0).at(1).toString();
    QVERIFY2(message.contains("other.ply") && message.contains("topology"), qPrintable(message));
    QVERIFY(body_->colourMap() != ColourMap::DistanceToReference);
  }

  // The mean body as the reference: the map is the body's distance to the mean, exactly as the
  // distance-to-mean map shows it.
  void aLoadedReferenceColoursTheDistanceToIt() {
    session_->setTarget(waist_, session_->range(waist_).mean + 2 * session_->range(waist_).sd);
    waitForFinal();
    body_->setColourMap(ColourMap::DistanceToMean);
    const std::vector<render::Rgb> toMean = viewport_->scene().vertexColours();
    const QString path = dir_.filePath("mean.ply");
    writeMesh(path.toStdString(), TriangleMesh{meanShape(session_->model()), session_->model().faces});
    QSignalSpy changed(body_.get(), &BodyView::colourMapChanged);
    QVERIFY(body_->loadReference(path));
    QCOMPARE(body_->colourMap(), ColourMap::DistanceToReference);
    QCOMPARE(changed.count(), 1);
    const std::vector<render::Rgb> toReference = viewport_->scene().vertexColours();
    QCOMPARE(toReference.size(), toMean.size());
    int differ = 0;
    for (std::size_t i = 0; i < toMean.size(); ++i)
      for (int k = 0; k < 3; ++k) differ += std::abs(toMean[i][k] - toReference[i][k]) > 2;
    QCOMPARE(differ, 0); // PLY rounds coordinates to float: colours within a step
    QVERIFY(toMean != std::vector<render::Rgb>(toMean.size(), render::divergingColour(0.0, 1.0)));
    body_->setColourMap(ColourMap::None);
    QVERIFY(!viewport_->scene().hasColourMap());
  }

  void overlaysAndHighlightReachTheScene() {
    QSignalSpy visible(body_.get(), &BodyView::overlaysVisibleChanged);
    body_->setOverlaysVisible(false);
    body_->setOverlaysVisible(false);
    QCOMPARE(visible.count(), 1); // only changes are announced
    QVERIFY(!viewport_->scene().overlaysVisible());
    body_->setOverlaysVisible(true);
    body_->setHighlight(waist_);
    QCOMPARE(viewport_->scene().highlight(), waist_);
    body_->setHighlight(-1);
    QCOMPARE(viewport_->scene().highlight(), -1);
  }
};

QTEST_MAIN(BodyViewTest)
#include "BodyViewTest.moc"
