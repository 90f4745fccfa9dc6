#pragma once
// Draws the measurements of one built-in subject: a correlated normal vector with the ANSUR II
// per-sex means, SDs and correlations (AnsurStatistics), each standard score limited to
// +-3 SD, turned into the fitter's targets: the ANSUR columns, the torso's breadth / depth
// proportions at the chest, waist and buttock (relative to the template's), and the morph
// amounts (bust, belly, buttocks, muscle) from the subject's depth and girth scores.
// Deterministic: subject i of a seed is the same whatever the number of subjects.

#include "core/population/AnsurStatistics.h"
#include "core/population/synthetic/BodyFitter.h"

#include <Eigen/Cholesky>

#include <cstdint>

namespace mensura::synth {

struct SampledSubject {
  Sex sex = Sex::Female;
  Eigen::VectorXd scores; // standard scores per ansurStatisticsColumns() entry
  BodyTargets targets;
};

class SubjectSampler {
public:
  // seed: in; maxScore: in, the limit on every standard score
  explicit SubjectSampler(std::uint64_t seed, double maxScore = 3.0);

  // Subject `index` of this seed, of the given sex.
  SampledSubject subject(int index, Sex sex) const;
  // The targets for given standard scores (one per column), e.g. an extreme on purpose.
  static BodyTargets targetsFor(Sex sex, const Eigen::VectorXd& scores);

private:
  std::uint64_t seed_;
  double maxScore_;
  std::array<Eigen::MatrixXd, 2> cholesky_; // lower factors of the correlations [female, male]
};

} // namespace mensura::synth
