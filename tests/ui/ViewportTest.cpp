// The Qt6 viewport hosting VTK (runs under xvfb-run): it draws the body, the mouse rotates the
// camera, a click on a drawn measurement picks it, keys switch views, and draft frames skip the
// edge smoothing.
#include "ui/Viewport.h"

#include "core/mesh/AnalyticShapes.h"
#include "ui/SurfaceFormat.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QSignalSpy>
#include <QtTest>

using namespace mensura;

namespace {
constexpr int segments = 40, rings = 21;

Linearisation ringLoop(int ring) {
  Linearisation l;
  for (int j = 0; j < segments; ++j)
    l.segments.push_back(
        {{ring * segments + j, ring * segments + j, 0.0},
         {ring * segments + (j + 1) % segments, ring * segments + (j + 1) % segments, 0.0}});
  return l;
}

Eigen::Vector3d cameraPosition(ui::Viewport& v) {
  double p[3];
  v.scene().renderer()->GetActiveCamera()->GetPosition(p);
  return {p[0], p[1], p[2]};
}

// Pixels whose colour is far from the background's (sampled at the left edge of each row).
int bodyPixels(const QImage& image) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y) {
    const QColor background = image.pixelColor(0, y);
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      count += std::abs(c.red() - background.red()) + std::abs(c.green() - background.green()) +
                   std::abs(c.blue() - background.blue()) >
               40;
    }
  }
  return count;
}
} // namespace

class ViewportTest : public QObject {
  Q_OBJECT
public:
  static void initMain() { ui::setDefaultSurfaceFormat(); }

private:
  std::unique_ptr<ui::Viewport> viewport_;
  TriangleMesh mesh_ = cappedCylinder(200.0, 1700.0, segments, rings);

private slots:
  void initTestCase() {
    viewport_ = std::make_unique<ui::Viewport>();
    viewport_->resize(400, 500);
    viewport_->scene().setMesh(mesh_.vertices, mesh_.faces);
    viewport_->scene().setOverlays({{4, ringLoop(10), 0.0}});
    viewport_->show();
    QVERIFY(QTest::qWaitForWindowExposed(viewport_.get()));
    QTRY_VERIFY(viewport_->framesDrawn() > 0);
  }
  void init() { viewport_->resetView(); }
  void cleanupTestCase() { viewport_.reset(); }

  void drawsTheBody() {
    const QImage image = viewport_->grabFramebuffer();
    QVERIFY(!image.isNull());
    QVERIFY2(bodyPixels(image) > image.width() * image.height() / 10,
             qPrintable(QString("only %1 body pixels").arg(bodyPixels(image))));
    // Opaque, not a transparent grab.
    QCOMPARE(image.pixelColor(5, 5).alpha(), 255);
  }
  // A draft frame is drawn at 2/5 of the size without the edge smoothing, so it differs from
  // the finished frame; finishedFrame() draws a finished one whatever is on screen, and ending
  // the draft draws finished frames again.
  void draftFramesSkipTheSmoothing() {
    const QImage finished = viewport_->grabFramebuffer();
    viewport_->setDraft(true);
    const QImage draft = viewport_->grabFramebuffer();
    QVERIFY(!viewport_->scene().renderer()->GetUseFXAA());
    QVERIFY(draft != finished);
    // The same body, with rougher edges: scaled up, its outline spreads by about a pixel (2.5 %
    // more body pixels at 400 x 500, under 2 % at half size).
    QVERIFY2(std::abs(bodyPixels(draft) - bodyPixels(finished)) < bodyPixels(finished) / 33,
             qPrintable(QString("%1 vs %2").arg(bodyPixels(draft)).arg(bodyPixels(finished))));
    // Drawn smaller and scaled up: nothing of the frame before shows at its edges (its
    // mid-height ring once did, in the top row).
    for (int x = 0; x < draft.width(); ++x)
      for (const int y : {0, draft.height() - 1}) {
        const QColor a = draft.pixelColor(x, y), b = finished.pixelColor(x, y);
        QVERIFY2(std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
                         std::abs(a.blue() - b.blue()) < 30,
                 qPrintable(QString("pixel %1, %2").arg(x).arg(y)));
      }
    QCOMPARE(viewport_->finishedFrame(), finished);
    QVERIFY(viewport_->draft());
    viewport_->setDraft(false);
    QCOMPARE(viewport_->grabFramebuffer(), finished);
  }
  void dragRotatesTheCamera() {
    const Eigen::Vector3d before = cameraPosition(*viewport_);
    QTest::mousePress(viewport_.get(), Qt::LeftButton, {}, QPoint(200, 250));
    for (int i = 1; i <= 10; ++i) {
      QMouseEvent move(QEvent::MouseMove, QPointF(200 + 10 * i, 250),
                       viewport_->mapToGlobal(QPointF(200 + 10 * i, 250)), Qt::NoButton,
                       Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(viewport_.get(), &move);
    }
    QTest::mouseRelease(viewport_.get(), Qt::LeftButton, {}, QPoint(300, 250));
    const Eigen::Vector3d after = cameraPosition(*viewport_);
    QVERIFY2((after - before).norm() > 100.0, "the camera did not move");
  }
  void clickPicksTheMeasurement() {
    QSignalSpy picked(viewport_.get(), &ui::Viewport::measurementPicked);
    // Ring 10 is at mid height, the middle of the front view.
    vtkRenderer* r = viewport_->scene().renderer();
    const Eigen::Vector3d p = mesh_.vertices.row(10 * segments + segments / 4).transpose();
    r->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    const double dpr = viewport_->devicePixelRatioF();
    const QPoint click(static_cast<int>(d[0] / dpr),
                       static_cast<int>(viewport_->height() - d[1] / dpr));
    QTest::mouseClick(viewport_.get(), Qt::LeftButton, {}, click);
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.at(0).at(0).toInt(), 4);
    QTest::mouseClick(viewport_.get(), Qt::LeftButton, {}, QPoint(5, 5)); // empty background
    QCOMPARE(picked.count(), 1);
  }
  void keysSwitchViews() {
    const Eigen::Vector3d front = cameraPosition(*viewport_);
    QVERIFY(front.z() > 1000); // in front of a +z-facing body
    QTest::keyClick(viewport_.get(), Qt::Key_2);
    const Eigen::Vector3d side = cameraPosition(*viewport_);
    QVERIFY2(side.x() < -1000, "side view is not from the body's right (-x)");
    QTest::keyClick(viewport_.get(), Qt::Key_T);
    QVERIFY(cameraPosition(*viewport_).y() > 2000);
    QTest::keyClick(viewport_.get(), Qt::Key_R);
    QVERIFY((cameraPosition(*viewport_) - front).norm() < 1e-6);
  }
};

QTEST_MAIN(ViewportTest)
#include "ViewportTest.moc"
