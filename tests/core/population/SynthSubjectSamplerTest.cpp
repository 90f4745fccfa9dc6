// The built-in population's subject draws: deterministic per seed and index, scores limited to
// +-maxScore, and over many draws the ANSUR II correlations, means and SDs they are drawn from;
// the targets of given scores: ANSUR's values, the torso aspects, the chest and buttock heights
// kept clear of the armpit and the crotch, and the morph amounts of the mean woman and man.
#include "core/population/synthetic/SubjectSampler.h"

#include <QtTest>

#include <cmath>

using namespace mensura;
using namespace mensura::synth;

namespace {
const AnsurStatistics& women() {
  return embeddedAnsurStatistics(Sex::Female);
}
} // namespace

class SynthSubjectSamplerTest : public QObject {
  Q_OBJECT
private slots:
  void drawsAreDeterministicAndLimited() {
    const SubjectSampler a(7), same(7), other(8), narrow(7, 1.0);
    QCOMPARE(a.subject(3, Sex::Female).scores, same.subject(3, Sex::Female).scores);
    QVERIFY(a.subject(3, Sex::Female).scores != other.subject(3, Sex::Female).scores);
    QVERIFY(a.subject(3, Sex::Female).scores != a.subject(4, Sex::Female).scores);
    QVERIFY(a.subject(3, Sex::Female).scores != a.subject(3, Sex::Male).scores);
    QCOMPARE(a.subject(3, Sex::Male).sex, Sex::Male);
    double largest = 0;
    for (int i = 0; i < 200; ++i) {
      QVERIFY(a.subject(i, Sex::Male).scores.cwiseAbs().maxCoeff() <= 3.0);
      largest = std::max(largest, narrow.subject(i, Sex::Male).scores.cwiseAbs().maxCoeff());
    }
    QCOMPARE(largest, 1.0); // some score reached the limit, none passed it
  }

  void manyDrawsFollowAnsur() {
    const SubjectSampler sampler(11);
    const int n = 3000;
    const AnsurStatistics& s = women();
    const int stature = s.column("stature"), crotch = s.column("crotchheight"),
              waist = s.column("waistcircumference"), foot = s.column("footlength");
    Eigen::MatrixXd scores(n, s.columns.size());
    for (int i = 0; i < n; ++i)
      scores.row(i) = sampler.subject(i, Sex::Female).scores.transpose();
    const Eigen::RowVectorXd mean = scores.colwise().mean();
    const Eigen::MatrixXd centred = scores.rowwise() - mean;
    const Eigen::MatrixXd covariance = centred.transpose() * centred / double(n - 1);
    const auto correlation = [&](int a, int b) {
      return covariance(a, b) / std::sqrt(covariance(a, a) * covariance(b, b));
    };
    // Standard error of a correlation ~ (1 - r^2) / sqrt(n), of a mean 1 / sqrt(n).
    for (const auto& [a, b] : {std::pair{stature, crotch}, {stature, waist}, {waist, foot}})
      QVERIFY2(
          std::abs(correlation(a, b) - s.correlation(a, b)) < 0.05,
          qPrintable(QString("%1 against %2").arg(correlation(a, b)).arg(s.correlation(a, b))));
    QVERIFY(mean.cwiseAbs().maxCoeff() < 0.08);
    for (Eigen::Index c = 0; c < covariance.rows(); ++c)
      QVERIFY2(std::abs(std::sqrt(covariance(c, c)) - 1.0) < 0.06,
               s.columns[std::size_t(c)].c_str());
  }

  void theMeanScoresGiveTheMeanBody() {
    for (const Sex sex : {Sex::Female, Sex::Male}) {
      const AnsurStatistics& s = embeddedAnsurStatistics(sex);
      const BodyTargets t =
          SubjectSampler::targetsFor(sex, Eigen::VectorXd::Zero(Eigen::Index(s.columns.size())));
      QCOMPARE(t.values.at("stature"), s.mean[s.column("stature")]);
      QCOMPARE(t.values.at("waistcircumference"), s.mean[s.column("waistcircumference")]);
      // Breadths and depths become the aspects, not targets; at the mean they are the mean
      // person's proportion over the average of the two sexes', near 1.
      QVERIFY(!t.values.count("chestbreadth") && !t.values.count("buttockdepth"));
      for (const double aspect : {t.chestAspect, t.waistAspect, t.buttockAspect})
        QVERIFY(aspect > 0.9 && aspect < 1.1);
      const bool male = sex == Sex::Male;
      QCOMPARE(t.morphs[std::size_t(Morph::Bust)], male ? 0.0 : 1.0);
      QCOMPARE(t.morphs[std::size_t(Morph::Belly)], male ? 0.5 : 0.35);
      QCOMPARE(t.morphs[std::size_t(Morph::Buttocks)], male ? 0.4 : 0.8);
      QCOMPARE(t.morphs[std::size_t(Morph::Muscle)], male ? 0.8 : 0.2);
    }
    // The women's and men's aspects lie on either side of 1 together: the template is between.
    const BodyTargets w = SubjectSampler::targetsFor(
        Sex::Female, Eigen::VectorXd::Zero(Eigen::Index(women().columns.size())));
    const BodyTargets m = SubjectSampler::targetsFor(
        Sex::Male,
        Eigen::VectorXd::Zero(Eigen::Index(embeddedAnsurStatistics(Sex::Male).columns.size())));
    QVERIFY((w.buttockAspect - 1.0) * (m.buttockAspect - 1.0) <= 0.0);
  }

  void chestAndButtockKeepClearOfArmpitAndCrotch() {
    const AnsurStatistics& s = women();
    Eigen::VectorXd scores = Eigen::VectorXd::Zero(Eigen::Index(s.columns.size()));
    scores[s.column("chestheight")] = 3.0;     // a chest plane high up ...
    scores[s.column("acromialheight")] = -3.0; // ... under low shoulders
    scores[s.column("buttockheight")] = -3.0;  // a low buttock ...
    scores[s.column("crotchheight")] = 3.0;    // ... over a high crotch
    const BodyTargets t = SubjectSampler::targetsFor(Sex::Female, scores);
    const double stature = t.values.at("stature");
    QVERIFY(std::abs(t.values.at("chestheight") -
                     (t.values.at("acromialheight") - 0.064 * stature)) < 1e-9);
    QVERIFY(std::abs(t.values.at("buttockheight") -
                     (t.values.at("crotchheight") + 0.015 * stature)) < 1e-9);
    // Bust and buttocks grow with their depth scores, within [0, 2].
    scores.setZero();
    scores[s.column("chestdepth")] = 3.0;
    scores[s.column("buttockdepth")] = 3.0;
    const BodyTargets deep = SubjectSampler::targetsFor(Sex::Female, scores);
    QCOMPARE(deep.morphs[std::size_t(Morph::Bust)], 2.0);     // 1 + 0.45 * 3, at the limit
    QCOMPARE(deep.morphs[std::size_t(Morph::Buttocks)], 2.0); // 0.8 + 0.45 * 4.5
  }
};

QTEST_APPLESS_MAIN(SynthSubjectSamplerTest)
#include "SynthSubjectSamplerTest.moc"
