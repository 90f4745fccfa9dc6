#include "core/population/makehuman/MacroWeights.h"

#include <QtTest>

#include <map>

using namespace mensura::makehuman;

namespace {

std::map<std::string, double> weightsOf(const MacroSettings& s) {
  std::map<std::string, double> out;
  for (const WeightedTarget& w : macroTargetWeights(s)) {
    if (out.count(w.name)) qFatal("target listed twice: %s", w.name.c_str());
    out[w.name] = w.weight;
  }
  return out;
}

double sumWithPrefix(const std::map<std::string, double>& w, const std::string& prefix) {
  double sum = 0;
  for (const auto& [name, weight] : w)
    if (name.starts_with(prefix)) sum += weight;
  return sum;
}

bool fuzzy(double a, double b) {
  return std::abs(a - b) < 1e-12;
}

} // namespace

class MakeHumanMacroWeightsTest : public QObject {
  Q_OBJECT
private slots:
  void ageSliderMapsYears() {
    QCOMPARE(ageSliderFromYears(1), 0.0);
    QCOMPARE(ageSliderFromYears(25), 0.5);
    QCOMPARE(ageSliderFromYears(90), 1.0);
    QVERIFY(fuzzy(ageSliderFromYears(18), 17.0 / 48.0));
    QVERIFY(fuzzy(ageSliderFromYears(70), 0.5 + 45.0 / 130.0));
    for (double years : {1.0, 11.0, 18.0, 25.0, 40.0, 70.0, 90.0})
      QVERIFY(fuzzy(yearsFromAgeSlider(ageSliderFromYears(years)), years));
  }

  void ageFactorsFollowMakeHuman() {
    // a = 0.25 (13 years): baby = max(0, 1 - 1.33325) = 0, young = 3.2 * 0.0625 = 0.2,
    // child = min(1, 1.33325) - 0.2 = 0.8.
    const AgeFactors teen = ageFactors(0.25);
    QVERIFY(fuzzy(teen.baby, 0.0));
    QVERIFY(fuzzy(teen.young, 0.2));
    QVERIFY(fuzzy(teen.child, 0.8));
    QVERIFY(fuzzy(teen.old, 0.0));
    // a = 0.1: baby = 1 - 0.5333 = 0.4667, young = 0, child = 0.5333.
    const AgeFactors small = ageFactors(0.1);
    QVERIFY(fuzzy(small.baby, 1.0 - 0.5333));
    QVERIFY(fuzzy(small.child, 0.5333));
    QVERIFY(fuzzy(small.young, 0.0));
    // a = 0.8: old = 0.6, young = 0.4.
    const AgeFactors older = ageFactors(0.8);
    QVERIFY(fuzzy(older.old, 0.6));
    QVERIFY(fuzzy(older.young, 0.4));
    QVERIFY(fuzzy(older.child + older.baby, 0.0));
    const AgeFactors at25 = ageFactors(0.5);
    QVERIFY(fuzzy(at25.young, 1.0));
    QVERIFY(fuzzy(at25.old + at25.child + at25.baby, 0.0));
  }

  void levelFactors_data() {
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("min");
    QTest::addColumn<double>("middle");
    QTest::addColumn<double>("max");
    QTest::newRow("0") << 0.0 << 1.0 << 0.0 << 0.0;
    QTest::newRow("0.2") << 0.2 << 0.6 << 0.4 << 0.0;
    QTest::newRow("0.5") << 0.5 << 0.0 << 1.0 << 0.0;
    QTest::newRow("0.8") << 0.8 << 0.0 << 0.4 << 0.6;
    QTest::newRow("1") << 1.0 << 0.0 << 0.0 << 1.0;
  }
  void levelFactors() {
    QFETCH(double, x);
    QFETCH(double, min);
    QFETCH(double, middle);
    QFETCH(double, max);
    const LevelFactors f = mensura::makehuman::levelFactors(x);
    QVERIFY(fuzzy(f.min, min));
    QVERIFY(fuzzy(f.middle, middle));
    QVERIFY(fuzzy(f.max, max));
  }

  void productRuleAsInProvenance() {
    // PROVENANCE.md: w(height/female-young-averagemuscle-maxweight-maxheight)
    //   = female * young * averagemuscle * maxweight * maxheight.
    MacroSettings s;
    s.gender = 0.3;      // female 0.7, male 0.3
    s.age = 0.6;         // old 0.2, young 0.8
    s.muscle = 0.5;      // averagemuscle 1
    s.weight = 0.8;      // maxweight 0.6, averageweight 0.4
    s.height = 0.7;      // maxheight 0.4
    s.proportions = 0.9; // idealproportions 0.8
    s.breastSize = 0.25; // mincup 0.5, averagecup 0.5
    s.breastFirmness = 1.0;
    const auto w = weightsOf(s);
    QVERIFY(fuzzy(w.at("macrodetails/height/female-young-averagemuscle-maxweight-maxheight"),
                  0.7 * 0.8 * 1.0 * 0.6 * 0.4));
    QVERIFY(fuzzy(w.at("macrodetails/height/male-old-averagemuscle-averageweight-maxheight"),
                  0.3 * 0.2 * 1.0 * 0.4 * 0.4));
    QVERIFY(
        fuzzy(w.at("macrodetails/universal-male-young-averagemuscle-maxweight"), 0.3 * 0.8 * 0.6));
    QVERIFY(fuzzy(w.at("macrodetails/proportions/female-old-averagemuscle-maxweight-"
                       "idealproportions"),
                  0.7 * 0.2 * 0.6 * 0.8));
    QVERIFY(fuzzy(w.at("breast/female-young-averagemuscle-maxweight-mincup-maxfirmness"),
                  0.7 * 0.8 * 0.6 * 0.5 * 1.0));
    QVERIFY(fuzzy(w.at("breast/female-young-averagemuscle-averageweight-averagecup-maxfirmness"),
                  0.7 * 0.8 * 0.4 * 0.5 * 1.0));
    QVERIFY(fuzzy(w.at("macrodetails/caucasian-female-young"), 0.7 * 0.8 / 3.0));
    // Zero factors leave their targets out; words without files are never listed.
    QVERIFY(!w.count("macrodetails/height/female-young-averagemuscle-maxweight-minheight"));
    QVERIFY(!w.count("macrodetails/universal-female-baby-averagemuscle-maxweight"));
    for (const auto& [name, weight] : w) {
      QVERIFY2(weight > 0, name.c_str());
      QVERIFY2(name.find("averageheight") == std::string::npos, name.c_str());
      QVERIFY2(name.find("regularproportions") == std::string::npos, name.c_str());
      QVERIFY2(name.find("averagecup-averagefirmness") == std::string::npos, name.c_str());
      QVERIFY2(!name.starts_with("breast/male"), name.c_str());
    }
  }

  void factorsOfEachMacroSumToOne() {
    MacroSettings s;
    s.gender = 0.35;
    s.age = 0.42; // child and young
    s.muscle = 0.1;
    s.weight = 0.66;
    const auto w = weightsOf(s);
    QVERIFY(fuzzy(sumWithPrefix(w, "macrodetails/universal-"), 1.0));
    QVERIFY(fuzzy(sumWithPrefix(w, "macrodetails/african-") +
                      sumWithPrefix(w, "macrodetails/asian-") +
                      sumWithPrefix(w, "macrodetails/caucasian-"),
                  1.0));
    // Default height and proportions add nothing (no averageheight/regularproportions files).
    QVERIFY(fuzzy(sumWithPrefix(w, "macrodetails/height/"), 0.0));
    QVERIFY(fuzzy(sumWithPrefix(w, "macrodetails/proportions/"), 0.0));
  }

  void ethnicValuesAreNormalised() {
    MacroSettings s;
    s.gender = 1.0;
    s.african = 2.0;
    s.asian = 1.0;
    s.caucasian = 1.0;
    const auto w = weightsOf(s);
    QVERIFY(fuzzy(w.at("macrodetails/african-male-young"), 0.5));
    QVERIFY(fuzzy(w.at("macrodetails/asian-male-young"), 0.25));
    s.african = s.asian = s.caucasian = 0.0; // all zero: MakeHuman's default third each
    QVERIFY(fuzzy(weightsOf(s).at("macrodetails/caucasian-male-young"), 1.0 / 3.0));
  }

  void defaultYoungMaleUsesOnlyNeutralTargets() {
    MacroSettings s;
    s.gender = 1.0;
    const auto w = weightsOf(s);
    QCOMPARE(w.size(), std::size_t{4}); // three ethnic targets and the header-only universal
    QVERIFY(fuzzy(w.at("macrodetails/universal-male-young-averagemuscle-averageweight"), 1.0));
    QVERIFY(isNeutralMacroTarget("macrodetails/universal-male-young-averagemuscle-averageweight"));
    QVERIFY(!isNeutralMacroTarget("macrodetails/universal-male-young-maxmuscle-averageweight"));
    QVERIFY(!isNeutralMacroTarget("macrodetails/african-male-young"));
  }
};

QTEST_APPLESS_MAIN(MakeHumanMacroWeightsTest)
#include "MakeHumanMacroWeightsTest.moc"
