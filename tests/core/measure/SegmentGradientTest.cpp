#include "core/measure/SegmentGradient.h"

#include <QtTest>

using namespace mensura;

namespace {
double total(const Linearisation& lin, const Vertices& v) {
  double sum = 0;
  for (const Segment& s : lin.segments)
    sum += lin.segmentLength(s, v);
  return sum;
}

// Central differences over every coordinate of a small point set.
Vertices finiteDifferences(const Linearisation& lin, Vertices v) {
  Vertices out = Vertices::Zero(v.rows(), 3);
  const double step = 1e-6;
  for (int i = 0; i < v.rows(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double x = v(i, c);
      v(i, c) = x + step;
      const double up = total(lin, v);
      v(i, c) = x - step;
      const double down = total(lin, v);
      v(i, c) = x;
      out(i, c) = (up - down) / (2 * step);
    }
  return out;
}

Vertices dense(const VertexGradient& g, int rows) {
  Vertices out = Vertices::Zero(rows, 3);
  for (const auto& [v, d] : g)
    out.row(v) += d.transpose();
  return out;
}
} // namespace

class SegmentGradientTest : public QObject {
  Q_OBJECT
private slots:
  void compactSortsAndMerges() {
    VertexGradient g{{4, {1, 0, 0}}, {2, {0, 1, 0}}, {4, {0, 0, 2}}, {2, {1, 1, 1}}};
    compactGradient(g);
    QCOMPARE(g.size(), std::size_t(2));
    QCOMPARE(g[0].first, 2);
    QCOMPARE(g[1].first, 4);
    QCOMPARE(g[0].second, Eigen::Vector3d(1, 2, 1));
    QCOMPARE(g[1].second, Eigen::Vector3d(1, 0, 2));
  }

  void fixedWeightSegmentsMatchFiniteDifferences() {
    Vertices v(5, 3);
    v << 0, 0, 0, 3, 1, 0, 1, 4, 2, -2, 1, 5, 2, 2, 2;
    Linearisation lin;
    lin.segments = {
        {{0, 1, 0.3}, {2, 2, 0.0}}, {{2, 3, 0.75}, {4, 1, 0.5}}, {{4, 4, 0}, {0, 3, 1}}};
    const Vertices expected = finiteDifferences(lin, v);
    const Vertices got = dense(segmentLengthGradient(lin, v), 5);
    QVERIFY2((got - expected).norm() < 1e-8 * expected.norm(),
             qPrintable(QString::number((got - expected).norm())));
  }

  void axisSegmentsUseTheSignOfTheProjection() {
    Vertices v(2, 3);
    v << 0, 5, 0, 1, 2, 3; // "to" is below "from"
    Linearisation lin;
    lin.axis = Eigen::Vector3d::UnitY();
    lin.segments = {{{0, 0, 0}, {1, 1, 0}}};
    const VertexGradient g = segmentLengthGradient(lin, v);
    QCOMPARE(g.size(), std::size_t(2));
    QCOMPARE(g[0].second, Eigen::Vector3d(0, 1, 0));
    QCOMPARE(g[1].second, Eigen::Vector3d(0, -1, 0));
    QVERIFY((dense(g, 2) - finiteDifferences(lin, v)).norm() < 1e-8);
  }

  void zeroLengthSegmentsContributeNothing() {
    Vertices v(2, 3);
    v << 1, 1, 1, 1, 1, 1;
    Linearisation lin;
    lin.segments = {{{0, 0, 0}, {1, 1, 0}}};
    QVERIFY(segmentLengthGradient(lin, v).empty());
  }
};

QTEST_APPLESS_MAIN(SegmentGradientTest)
#include "SegmentGradientTest.moc"
