#include "core/model/LandmarkTriangles.h"

#include <QtTest>

using namespace mensura;

namespace {
MeasurementDefinition straight(std::string name, int from, int to) {
  MeasurementDefinition m;
  m.name = std::move(name);
  m.label = m.name;
  m.shape = EuclideanDefinition{from, to};
  return m;
}

// The right arm's triangle acromion (0) - radiale (1) - stylion (2), the left upper arm
// (3 - 4) as its twin, and a height that is not a side. Three training bodies: the flattest has
// its sleeve 2 mm short of the two lengths.
Model armModel() {
  Model m;
  m.measurementSet.measurements = {straight("upper_arm_length_right", 0, 1),
                                   straight("lower_arm_length_right", 1, 2),
                                   straight("arm_length", 0, 2),
                                   straight("upper_arm_length_left", 3, 4)};
  MeasurementDefinition height;
  height.name = "stature";
  height.shape = HeightDefinition{5, -1};
  m.measurementSet.measurements.push_back(height);
  m.trainingMeasurements.resize(3, 5);
  m.trainingMeasurements << 330, 260, 580, 330, 1700, //
      340, 270, 608, 340, 1750,                       //
      320, 250, 560, 320, 1650;
  return m;
}
} // namespace

class LandmarkTrianglesTest : public QObject {
  Q_OBJECT
private slots:
  // The sleeve is the longest side of every training arm; the arm lengths never are.
  void findsTheSideThatIsTheLongestInTheTrainingBodies() {
    const Model m = armModel();
    const std::vector<LandmarkTriangle> t = landmarkTriangles(m);
    QCOMPARE(t.size(), std::size_t(1));
    QCOMPARE(t[0].longest, 2);
    std::vector<int> others{t[0].others[0], t[0].others[1]};
    std::sort(others.begin(), others.end());
    QCOMPARE(others, (std::vector<int>{0, 1}));
    QCOMPARE(t[0].flattest, -2.0); // 608 - 340 - 270
  }

  // An upper arm long against sleeve + lower arm (330 - 200 - 520 = -390, where the training
  // bodies reach -490 at most) is a possible arm with a bent elbow (520 < 330 + 200): left alone.
  // ANSUR II women's row 705 was moved so, and missed its sleeve by 13.5 mm.
  void aLongArmLengthIsNoContradiction() {
    const Model m = armModel();
    std::vector<std::optional<double>> targets{330.0, 200.0, 520.0, 330.0, 1700.0};
    QVERIFY(fitTargetsToTriangles(m, landmarkTriangles(m), targets).empty());
    QCOMPARE(*targets[2], 520.0);
  }

  void movesAnImpossibleSleeveAndItsArmLengthsByEqualShares() {
    const Model m = armModel();
    const auto triangles = landmarkTriangles(m);
    // ANSUR-like: sleeve 619 against 345 + 252 = 597, 22 mm too long (24 past the flattest).
    std::vector<std::optional<double>> targets{345.0, 252.0, 619.0, 345.0, 1737.0};
    const std::vector<TargetAdjustment> moved = fitTargetsToTriangles(m, triangles, targets);
    QCOMPARE(moved.size(), std::size_t(4)); // both upper arms, the lower arm, the sleeve
    QCOMPARE(*targets[2] - *targets[0] - *targets[1], -2.0);
    QVERIFY(std::abs(*targets[0] - 353.0) < 1e-9);
    QVERIFY(std::abs(*targets[1] - 260.0) < 1e-9);
    QVERIFY(std::abs(*targets[2] - 611.0) < 1e-9);
    QCOMPARE(*targets[3], *targets[0]); // the left twin stays alike
    QCOMPARE(*targets[4], 1737.0);
    for (const TargetAdjustment& a : moved) {
      QVERIFY(a.reason.find("arm_length 619.0 mm exceeds") != std::string::npos);
      QCOMPARE(a.fitted, *targets[std::size_t(a.measurement)]);
    }
    const auto sleeve = std::find_if(moved.begin(), moved.end(), [](const auto& a) { return a.measurement == 2; });
    QVERIFY(sleeve != moved.end());
    QCOMPARE(sleeve->given, 619.0);
  }

  void leavesPossibleAndIncompleteTrianglesAlone() {
    const Model m = armModel();
    const auto triangles = landmarkTriangles(m);
    std::vector<std::optional<double>> possible{345.0, 252.0, 590.0, 345.0, 1737.0};
    QVERIFY(fitTargetsToTriangles(m, triangles, possible).empty());
    QCOMPARE(*possible[2], 590.0);
    std::vector<std::optional<double>> noSleeve{345.0, 252.0, std::nullopt, 345.0, 1737.0};
    QVERIFY(fitTargetsToTriangles(m, triangles, noSleeve).empty());
    // A twin given another value is the user's asymmetry: it is not moved.
    std::vector<std::optional<double>> asymmetric{345.0, 252.0, 619.0, 350.0, 1737.0};
    fitTargetsToTriangles(m, triangles, asymmetric);
    QCOMPARE(*asymmetric[3], 350.0);
  }
};

QTEST_GUILESS_MAIN(LandmarkTrianglesTest)
#include "LandmarkTrianglesTest.moc"
