#include "core/population/synthetic/SubjectSampler.h"

#include "core/population/makehuman/Random.h"

#include <algorithm>
#include <cmath>

namespace mensura::synth {

namespace {

int sexIndex(Sex sex) { return sex == Sex::Male ? 1 : 0; }

// The torso proportion breadth / depth of the mean man and woman, averaged: the template is
// built between the two.
double meanRatio(const char* breadth, const char* depth) {
  double r = 0.0;
  for (Sex sex : {Sex::Female, Sex::Male}) {
    const AnsurStatistics& s = embeddedAnsurStatistics(sex);
    r += 0.5 * s.mean[s.column(breadth)] / s.mean[s.column(depth)];
  }
  return r;
}

} // namespace

SubjectSampler::SubjectSampler(std::uint64_t seed, double maxScore)
    : seed_(seed), maxScore_(maxScore) {
  for (Sex sex : {Sex::Female, Sex::Male}) {
    const Eigen::MatrixXd& r = embeddedAnsurStatistics(sex).correlation;
    cholesky_[std::size_t(sexIndex(sex))] = Eigen::LLT<Eigen::MatrixXd>(r).matrixL();
  }
}

SampledSubject SubjectSampler::subject(int index, Sex sex) const {
  // One generator per subject and sex, so subjects do not depend on each other.
  makehuman::Random random(seed_ * 0x9E3779B97F4A7C15ull + std::uint64_t(index) * 2 +
                           std::uint64_t(sexIndex(sex)));
  const Eigen::MatrixXd& l = cholesky_[std::size_t(sexIndex(sex))];
  Eigen::VectorXd z(l.rows());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = random.normal();
  SampledSubject s;
  s.sex = sex;
  s.scores = (l * z).cwiseMax(-maxScore_).cwiseMin(maxScore_);
  s.targets = targetsFor(sex, s.scores);
  return s;
}

BodyTargets SubjectSampler::targetsFor(Sex sex, const Eigen::VectorXd& scores) {
  const AnsurStatistics& a = embeddedAnsurStatistics(sex);
  BodyTargets t;
  const auto value = [&](const char* column) {
    const int c = a.column(column);
    return a.mean[c] + a.sd[c] * scores[c];
  };
  const auto score = [&](const char* column) { return scores[a.column(column)]; };
  for (std::size_t c = 0; c < a.columns.size(); ++c)
    t.values[a.columns[c]] = a.mean[Eigen::Index(c)] + a.sd[Eigen::Index(c)] * scores[Eigen::Index(c)];
  // Breadths and depths shape the sections; their girths are what the fitter matches.
  t.chestAspect = value("chestbreadth") / value("chestdepth") / meanRatio("chestbreadth", "chestdepth");
  t.waistAspect = value("waistbreadth") / value("waistdepth") / meanRatio("waistbreadth", "waistdepth");
  t.buttockAspect = value("hipbreadth") / value("buttockdepth") / meanRatio("hipbreadth", "buttockdepth");
  // The chest girth is taken at chest height, horizontally, and must pass below the armpits,
  // which lie about 110 mm (men) and 95 mm (women) below the acromion with an SD of only 12 mm
  // (ANSUR II axillaheight). Chest height itself varies more: below ANSUR's 1st percentile of
  // acromion - chest (103 mm men, 110 mm women) its plane would run through the armpit, so it
  // is kept at least 6.4 % of stature (about 112 / 104 mm) below the acromion. On the ANSUR II
  // rows that lowers it for 2.6 % of the men and 0.3 % of the women, by a median 4-5 mm.
  const double acromion = t.values.at("acromialheight");
  double& chest = t.values.at("chestheight");
  chest = std::min(chest, acromion - 0.064 * t.values.at("stature"));
  // Buttock height is the level of the buttocks' furthest protrusion, which on 1 man in 20
  // in ANSUR II is within 8 mm of the crotch (on 1 in 100 below it). The template's buttock
  // station cannot come closer to its crotch than 30 % of their distance (BodyFitter keeps the
  // torso's anchors in order), so it is kept 1.5 % of stature above the crotch: on the ANSUR
  // rows that raises it for 24 % of the men and 5 % of the women, by a median 9 / 6 mm.
  double& buttock = t.values.at("buttockheight");
  buttock = std::max(buttock, t.values.at("crotchheight") + 0.015 * t.values.at("stature"));
  for (const char* c : {"chestbreadth", "chestdepth", "waistbreadth", "waistdepth", "hipbreadth",
                        "buttockdepth"})
    t.values.erase(c);
  const auto amount = [](double base, double s) { return std::clamp(base + 0.45 * s, 0.0, 2.0); };
  const bool male = sex == Sex::Male;
  // Bust: women's chest depth beyond what their chest breadth implies.
  t.morphs[std::size_t(Morph::Bust)] =
      male ? 0.0 : amount(1.0, score("chestdepth") - 0.5 * score("chestbreadth"));
  // Belly: waist depth, more so where it exceeds the waist breadth.
  t.morphs[std::size_t(Morph::Belly)] =
      amount(male ? 0.5 : 0.35, score("waistdepth") + 0.5 * (score("waistdepth") - score("waistbreadth")));
  // Buttocks: buttock depth beyond the hip breadth.
  t.morphs[std::size_t(Morph::Buttocks)] =
      amount(male ? 0.4 : 0.8, score("buttockdepth") + 0.5 * (score("buttockdepth") - score("hipbreadth")));
  // Muscle: arm and calf girths above what the waist implies.
  t.morphs[std::size_t(Morph::Muscle)] =
      amount(male ? 0.8 : 0.2, 0.5 * (score("bicepscircumferenceflexed") + score("calfcircumference")) -
                                   0.5 * score("waistcircumference"));
  return t;
}

} // namespace mensura::synth
