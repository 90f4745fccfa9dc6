#include "core/measure/ConvexHull2D.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace mensura;

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = a - o, v = b - o;
  return u.x() * v.y() - u.y() * v.x();
}
} // namespace

class ConvexHull2DTest : public QObject {
  Q_OBJECT
private slots:
  void squareWithInnerEdgeAndRepeatedPoints() {
    const std::vector<Eigen::Vector2d> p{{0, 0},   {1, 0},   {1, 1}, {0, 1},     {0.5, 0.5},
                                         {0.5, 0}, {1, 0.5}, {1, 1}, {0.2, 0.7}, {0, 0}};
    const std::vector<int> hull = convexHull2D(p);
    // Counter-clockwise from the lowest (x, y); of repeated points any one may stand for them.
    const std::vector<Eigen::Vector2d> expected{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    QCOMPARE(hull.size(), expected.size());
    for (std::size_t i = 0; i < hull.size(); ++i)
      QCOMPARE(p[std::size_t(hull[i])], expected[i]);
  }

  void degenerateInputs() {
    QVERIFY(convexHull2D(std::vector<Eigen::Vector2d>{}).empty());
    QCOMPARE(convexHull2D(std::vector<Eigen::Vector2d>{{3, 4}}).size(), std::size_t(1));
    QCOMPARE(convexHull2D(std::vector<Eigen::Vector2d>{{3, 4}, {3, 4}}).size(), std::size_t(1));
    const std::vector<Eigen::Vector2d> line{{2, 2}, {0, 0}, {1, 1}, {3, 3}, {1, 1}};
    QCOMPARE(convexHull2D(line), (std::vector<int>{1, 3}));
    const double nan = std::nan("");
    const std::vector<Eigen::Vector2d> withNan{{0, 0}, {nan, 1}, {1, 0}, {0, nan}, {0, 1}};
    QCOMPARE(convexHull2D(withNan), (std::vector<int>{0, 2, 4}));
    QVERIFY(convexHull2D(std::vector<Eigen::Vector2d>{{nan, nan}}).empty());
  }

  void randomCloudIsEnclosedByAConvexCounterClockwiseHull() {
    std::mt19937 rng(5);
    std::normal_distribution<double> gauss;
    std::vector<Eigen::Vector2d> p;
    for (int i = 0; i < 500; ++i)
      p.emplace_back(gauss(rng), 2 * gauss(rng));
    const std::vector<int> hull = convexHull2D(p);
    QVERIFY(hull.size() >= 5);
    const std::size_t m = hull.size();
    for (std::size_t i = 0; i < m; ++i) {
      const auto& a = p[std::size_t(hull[i])];
      const auto& b = p[std::size_t(hull[(i + 1) % m])];
      QVERIFY(cross(a, b, p[std::size_t(hull[(i + 2) % m])]) > 0); // strictly convex
      for (const auto& x : p)
        QVERIFY(cross(a, b, x) >= -1e-12); // everything on the left
    }
  }
};

QTEST_APPLESS_MAIN(ConvexHull2DTest)
#include "ConvexHull2DTest.moc"
