#include "core/model/ShapeSpace.h"

#include "core/mesh/AnalyticShapes.h"

#include <QtTest>

#include <random>

using namespace mensura;

namespace {
// n shapes: a base mesh plus known orthogonal modes with known standard deviations.
struct KnownModes {
  std::vector<Vertices> shapes;
  std::vector<Eigen::VectorXd> directions; // unit, orthogonal
  std::vector<double> sd;                  // sample SD of each mode's coefficients
};

KnownModes knownModes(int n) {
  const Vertices base = bodySizedTestMesh(1000).vertices;
  const Eigen::Index dims = base.size();
  KnownModes k;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(dims), b = Eigen::VectorXd::Zero(dims);
  for (Eigen::Index i = 0; i < dims; i += 3) {
    a(i + 1) = base(i / 3, 1); // stretch along y
    b(i) = 1.0;                // shift along x (orthogonal to the stretch)
  }
  a.normalize();
  b -= b.dot(a) * a;
  b.normalize();
  k.directions = {a, b};
  // Coefficients with zero mean and known spread: +-60 and +-20 in every combination.
  std::vector<double> ca, cb;
  for (int i = 0; i < n; ++i) {
    ca.push_back((i % 2 ? 60.0 : -60.0));
    cb.push_back((i / 2) % 2 ? 20.0 : -20.0);
  }
  for (int i = 0; i < n; ++i) {
    Vertices v = base;
    asShapeVector(v) += ca[std::size_t(i)] * a + cb[std::size_t(i)] * b;
    k.shapes.push_back(v);
  }
  const auto sampleSd = [n](const std::vector<double>& c) {
    double s = 0;
    for (double x : c)
      s += x * x;
    return std::sqrt(s / (n - 1));
  };
  k.sd = {sampleSd(ca), sampleSd(cb)};
  return k;
}

std::vector<const Vertices*> pointers(const std::vector<Vertices>& shapes) {
  std::vector<const Vertices*> p;
  for (const Vertices& s : shapes)
    p.push_back(&s);
  return p;
}

std::vector<Vertices> randomShapes(int n, unsigned seed) {
  const Vertices base = bodySizedTestMesh(1000).vertices;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 5.0);
  std::vector<Vertices> shapes;
  for (int i = 0; i < n; ++i) {
    Vertices v = base;
    for (Eigen::Index j = 0; j < v.size(); ++j)
      v.data()[j] += normal(rng);
    shapes.push_back(v);
  }
  return shapes;
}
} // namespace

class ShapeSpaceTest : public QObject {
  Q_OBJECT
private slots:
  void recoversKnownModesAndDeviations() {
    const KnownModes k = knownModes(8);
    const PrincipalComponents pc = principalComponents(pointers(k.shapes));
    QCOMPARE(pc.space.sd.size(), Eigen::Index(2)); // only two directions carry variance
    QVERIFY(std::abs(pc.space.sd(0) - k.sd[0]) < 1e-9 * k.sd[0]);
    QVERIFY(std::abs(pc.space.sd(1) - k.sd[1]) < 1e-9 * k.sd[0]);
    for (int c = 0; c < 2; ++c)
      QVERIFY(std::abs(std::abs(pc.space.basis.col(c).dot(k.directions[std::size_t(c)])) - 1.0) <
              1e-10);
  }

  void reconstructsEveryTrainingShape() {
    const std::vector<Vertices> shapes = randomShapes(12, 3);
    const PrincipalComponents pc = principalComponents(pointers(shapes));
    QCOMPARE(pc.space.sd.size(), Eigen::Index(11)); // n - 1 components carry the variance
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const Vertices back = shapeFromWeights(pc.space, pc.weights.row(Eigen::Index(i)).transpose());
      QVERIFY((back - shapes[i]).cwiseAbs().maxCoeff() < 1e-8);
      const Eigen::VectorXd w = weightsOfShape(pc.space, shapes[i]);
      QVERIFY((w - pc.weights.row(Eigen::Index(i)).transpose()).norm() < 1e-8);
    }
  }

  void basisIsOrthonormalAndOrderedAndSignFixed() {
    const std::vector<Vertices> shapes = randomShapes(9, 4);
    const PrincipalComponents pc = principalComponents(pointers(shapes));
    const Eigen::Index k = pc.space.sd.size();
    const Eigen::MatrixXd gram = pc.space.basis.transpose() * pc.space.basis;
    QVERIFY((gram - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff() < 1e-10);
    for (Eigen::Index c = 0; c + 1 < k; ++c)
      QVERIFY(pc.space.sd(c) >= pc.space.sd(c + 1));
    for (Eigen::Index c = 0; c < k; ++c) {
      Eigen::Index at = 0;
      pc.space.basis.col(c).cwiseAbs().maxCoeff(&at);
      QVERIFY(pc.space.basis(at, c) > 0.0);
      // sd is the sample SD of the weights
      const double sd = std::sqrt(pc.weights.col(c).squaredNorm() / double(shapes.size() - 1));
      QVERIFY(std::abs(sd - pc.space.sd(c)) < 1e-9 * sd);
    }
  }

  void varianceShareKeepsTheFewestComponents() {
    const std::vector<Vertices> shapes = randomShapes(10, 5);
    const PrincipalComponents all = principalComponents(pointers(shapes));
    const Eigen::VectorXd var = all.space.sd.array().square();
    const double share = 0.5;
    const PrincipalComponents some = principalComponents(pointers(shapes), share);
    const Eigen::Index k = some.space.sd.size();
    QVERIFY(k < all.space.sd.size());
    QVERIFY(var.head(k).sum() >= share * var.sum());
    QVERIFY(var.head(k - 1).sum() < share * var.sum());
    QVERIFY((some.space.basis - all.space.basis.leftCols(k)).cwiseAbs().maxCoeff() < 1e-12);
  }

  void refusesBadInput() {
    const std::vector<Vertices> one = randomShapes(1, 1);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, principalComponents(pointers(one)));
    std::vector<Vertices> same(3, randomShapes(1, 1).front());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, principalComponents(pointers(same)));
    std::vector<Vertices> mixed = randomShapes(3, 2);
    mixed[1].conservativeResize(mixed[1].rows() - 1, 3);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, principalComponents(pointers(mixed)));
    const std::vector<Vertices> fine = randomShapes(3, 2);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, principalComponents(pointers(fine), 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, principalComponents(pointers(fine), 1.5));
  }

  void cancels() {
    const std::vector<Vertices> shapes = randomShapes(3, 2);
    CancellationSource source;
    source.cancel();
    QVERIFY_THROWS_EXCEPTION(Cancelled, principalComponents(pointers(shapes), 1.0, source.token()));
  }
};

QTEST_APPLESS_MAIN(ShapeSpaceTest)
#include "ShapeSpaceTest.moc"
