#include "core/population/makehuman/AdultSampler.h"

#include <QtTest>

#include <cmath>

using namespace mensura::makehuman;

namespace {

bool same(const AdultSubject& a, const AdultSubject& b) {
  const MacroSettings &x = a.macros, &y = b.macros;
  return a.sex == b.sex && a.ageYears == b.ageYears && x.gender == y.gender && x.age == y.age &&
         x.muscle == y.muscle && x.weight == y.weight && x.height == y.height &&
         x.proportions == y.proportions && x.african == y.african && x.asian == y.asian &&
         x.caucasian == y.caucasian && x.breastSize == y.breastSize &&
         x.breastFirmness == y.breastFirmness && a.modifierValues == b.modifierValues;
}

} // namespace

class MakeHumanAdultSamplerTest : public QObject {
  Q_OBJECT
private slots:
  void subjectsAreDeterministicPerSeedAndIndex() {
    const AdultSampler a(5), b(5), c(6);
    for (int i = 0; i < 20; ++i)
      for (Sex sex : {Sex::Female, Sex::Male}) {
        QVERIFY(same(a.subject(i, sex), b.subject(i, sex)));
        QVERIFY(!same(a.subject(i, sex), c.subject(i, sex)));
      }
    QVERIFY(!same(a.subject(0, Sex::Male), a.subject(1, Sex::Male)));
  }

  void settingsAreAdultAndInRange() {
    const AdultSampler sampler(11);
    double maleWeight = 0, femaleWeight = 0;
    for (int i = 0; i < 300; ++i)
      for (Sex sex : {Sex::Female, Sex::Male}) {
        const AdultSubject s = sampler.subject(i, sex);
        QCOMPARE(s.sex, sex);
        QVERIFY(s.ageYears >= 18.0 && s.ageYears <= 70.0);
        QCOMPARE(s.macros.age, ageSliderFromYears(s.ageYears));
        const MacroSettings& m = s.macros;
        for (double v : {m.muscle, m.weight, m.height, m.proportions, m.african, m.asian,
                         m.caucasian, m.breastSize, m.breastFirmness})
          QVERIFY(v >= 0.0 && v <= 1.0);
        QVERIFY(std::abs(m.african + m.asian + m.caucasian - 1.0) < 1e-12);
        QVERIFY(sex == Sex::Male ? m.gender >= 0.85 : m.gender <= 0.15);
        if (sex == Sex::Male) QCOMPARE(m.breastSize, 0.5); // MakeHuman's neutral default
        QCOMPARE(s.modifierValues.size(), detailModifiers().size());
        for (double v : s.modifierValues)
          QVERIFY(v >= -1.0 && v <= 1.0);
        (sex == Sex::Male ? maleWeight : femaleWeight) += m.weight / 300.0;
      }
    // The calibrated means (AdultSampler.cpp), within sampling error.
    QVERIFY(std::abs(maleWeight - 0.90) < 0.03);
    QVERIFY(std::abs(femaleWeight - 0.763) < 0.03);
  }

  void withoutDetailTheMacrosAreUnchanged() {
    const AdultSampler detail(9, true), macrosOnly(9, false);
    const AdultSubject a = detail.subject(3, Sex::Female), b = macrosOnly.subject(3, Sex::Female);
    QCOMPARE(a.macros.weight, b.macros.weight);
    QCOMPARE(a.ageYears, b.ageYears);
    for (double v : b.modifierValues)
      QCOMPARE(v, 0.0);
    QVERIFY(std::any_of(a.modifierValues.begin(), a.modifierValues.end(),
                        [](double v) { return v != 0.0; }));
  }

  void modifiersBecomeSignedTargetWeights() {
    AdultSubject s;
    s.macros.gender = 1.0;
    s.modifierValues.assign(detailModifiers().size(), 0.0);
    std::size_t neck = 0, thighFat = 0;
    for (std::size_t k = 0; k < detailModifiers().size(); ++k) {
      if (detailModifiers()[k].name == "measure-neck-circ") neck = k;
      if (detailModifiers()[k].name == "upperleg-fat") thighFat = k;
    }
    s.modifierValues[neck] = -0.4;
    s.modifierValues[thighFat] = 0.25;
    std::map<std::string, double> w;
    for (const WeightedTarget& t : s.targetWeights())
      w[t.name] += t.weight;
    QCOMPARE(w.at("measure/measure-neck-circ-decr"), 0.4);
    QVERIFY(!w.count("measure/measure-neck-circ-incr"));
    QCOMPARE(w.at("armslegs/r-upperleg-fat-incr"), 0.25); // both sides move together
    QCOMPARE(w.at("armslegs/l-upperleg-fat-incr"), 0.25);
    QCOMPARE(w.at("macrodetails/universal-male-young-averagemuscle-averageweight"), 1.0);
  }
};

QTEST_APPLESS_MAIN(MakeHumanAdultSamplerTest)
#include "MakeHumanAdultSamplerTest.moc"
