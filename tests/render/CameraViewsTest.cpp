#include "render/CameraViews.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include <QtTest>

using namespace mensura::render;

namespace {
bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() < 1e-12;
}
} // namespace

class CameraViewsTest : public QObject {
  Q_OBJECT
private slots:
  void directionsForYUpZFront() {
    const Eigen::Vector3d up = Eigen::Vector3d::UnitY(), front = Eigen::Vector3d::UnitZ();
    QVERIFY(near(viewDirection(View::Front, up, front).towardsCamera, front));
    QVERIFY(near(viewDirection(View::Back, up, front).towardsCamera, -front));
    // A body facing +Z with Y up has its right hand towards -X.
    QVERIFY(near(viewDirection(View::Side, up, front).towardsCamera, -Eigen::Vector3d::UnitX()));
    QVERIFY(near(viewDirection(View::Top, up, front).towardsCamera, up));
    QVERIFY(near(viewDirection(View::Top, up, front).viewUp, front));
  }
  void directionsForZUpMinusYFront() {
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), front = -Eigen::Vector3d::UnitY();
    QVERIFY(near(viewDirection(View::Front, up, front).towardsCamera, front));
    QVERIFY(near(viewDirection(View::Front, up, front).viewUp, up));
    QVERIFY(near(viewDirection(View::Side, up, front).towardsCamera, -Eigen::Vector3d::UnitX()));
  }
  void names() {
    for (const View v : {View::Front, View::Side, View::Back, View::Top})
      QCOMPARE(viewFromString(toString(v)), std::optional<View>(v));
    QVERIFY(!viewFromString("bottom"));
  }
  void aimFitsTheBoxTightly() {
    // A standing body's box: tall and narrow.
    const Eigen::AlignedBox3d box(Eigen::Vector3d(-300, 0, -150), Eigen::Vector3d(300, 1750, 150));
    for (const double aspect : {0.5, 1.0, 2.0}) {
      for (const View v : {View::Front, View::Side, View::Top}) {
        vtkNew<vtkCamera> camera;
        aimCamera(*camera, box,
                  viewDirection(v, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()), aspect,
                  0.05);
        vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
        double largest = 0;
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
          double in[4] = {p.x(), p.y(), p.z(), 1.0}, out[4];
          m->MultiplyPoint(in, out);
          const double x = out[0] / out[3], y = out[1] / out[3];
          QVERIFY2(std::abs(x) <= 1.0 && std::abs(y) <= 1.0,
                   qPrintable(QString("view %1 aspect %2: corner at %3 %4")
                                  .arg(toString(v))
                                  .arg(aspect)
                                  .arg(x)
                                  .arg(y)));
          largest = std::max({largest, std::abs(x), std::abs(y)});
        }
        // Tight: the box reaches close to the edge on its tighter side.
        QVERIFY2(largest > 0.85,
                 qPrintable(QString("%1 %2: %3").arg(toString(v)).arg(aspect).arg(largest)));
      }
    }
  }
};

QTEST_APPLESS_MAIN(CameraViewsTest)
#include "CameraViewsTest.moc"
