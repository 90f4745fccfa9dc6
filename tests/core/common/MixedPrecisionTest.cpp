#include "core/common/MixedPrecision.h"

#include <Eigen/Core>
#include <QtTest>

#include <random>

using namespace mensura;

namespace {
using FloatRows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

FloatRows randomRows(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  FloatRows a(rows, cols);
  for (float& v : a.reshaped())
    v = normal(rng);
  return a;
}

// Equal to double rounding, relative to the size of the exact result.
bool agree(const Eigen::VectorXd& y, const Eigen::VectorXd& exact) {
  return y.size() == exact.size() &&
         (y.size() == 0 || (y - exact).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + exact.norm()));
}
} // namespace

class MixedPrecisionTest : public QObject {
  Q_OBJECT
private slots:
  // Both products equal the double product of the float matrix, whatever the CPU clone: sizes
  // below, at and past the eight accumulation chains, and empty ones.
  void agreesWithTheDoubleProduct_data() {
    QTest::addColumn<int>("rows");
    QTest::addColumn<int>("cols");
    for (const auto& [r, c] : {std::pair{1, 1}, {3, 7}, {5, 8}, {9, 17}, {300, 199}, {0, 4}})
      QTest::newRow(qPrintable(QString("%1x%2").arg(r).arg(c))) << r << c;
  }
  void agreesWithTheDoubleProduct() {
    QFETCH(int, rows);
    QFETCH(int, cols);
    const FloatRows a = randomRows(rows, cols, unsigned(rows * 1000 + cols));
    const Eigen::MatrixXd exact = a.cast<double>();
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(cols, -2.0, 3.0);
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(rows, 1.5, -0.5);

    Eigen::VectorXd y = Eigen::VectorXd::Constant(rows, 99.0);
    multiplyRows(a.data(), rows, cols, x.data(), y.data());
    QVERIFY(agree(y, exact * x));

    Eigen::VectorXd g = Eigen::VectorXd::Constant(cols, 99.0); // overwritten, not added to
    multiplyTransposed(a.data(), rows, cols, t.data(), g.data());
    QVERIFY(agree(g, exact.transpose() * t));
  }
};

QTEST_APPLESS_MAIN(MixedPrecisionTest)
#include "MixedPrecisionTest.moc"
