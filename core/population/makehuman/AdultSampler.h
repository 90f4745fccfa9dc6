#pragma once
// Random adult MakeHuman settings: the macro sliders plus a set of local "detail" modifiers
// (MakeHuman's measure/ targets and a few regional ones), drawn per sex from truncated normal
// distributions calibrated so that the bodies' ANSUR-sense measurements match ANSUR II per sex
// (see AdultSampler.cpp for the tables and how they were found). Deterministic: subject i of a
// seed is the same whatever the number of subjects.

#include "core/population/makehuman/MacroWeights.h"
#include "core/population/makehuman/Random.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mensura::makehuman {

enum class Sex { Female, Male };
const char* toString(Sex sex);

// A MakeHuman modifier with a signed value v in [-1, 1]: the target files
// "<target>-<minSuffix>" get weight max(0, -v) and "<target>-<maxSuffix>" max(0, v). Paired
// left/right modifiers list both targets and move together.
struct DetailModifier {
  std::string name;                 // "measure-neck-circ"
  std::vector<std::string> targets; // relative to targets/, without the suffix
  std::string minSuffix = "decr";
  std::string maxSuffix = "incr";
};

// The detail modifiers the sampler may set, in a fixed order.
const std::vector<DetailModifier>& detailModifiers();

// A normal distribution truncated to [lo, hi] (redrawn, see Random::truncatedNormal).
struct TruncatedNormal {
  double mean = 0, sd = 0, lo = 0, hi = 1;
};

struct SexDistribution {
  TruncatedNormal gender, ageYears, muscle, weight, height, proportions;
  TruncatedNormal breastSize, breastFirmness; // used for women only
  double ethnicConcentration = 1.0;           // Dirichlet alpha of the three ethnic values
  std::vector<TruncatedNormal> modifiers;     // one per detailModifiers() entry
};

// The calibrated distributions (AdultSampler.cpp).
const SexDistribution& adultDistribution(Sex sex);

struct AdultSubject {
  Sex sex = Sex::Female;
  double ageYears = 25;
  MacroSettings macros;
  std::vector<double> modifierValues; // one per detailModifiers() entry, in [-1, 1]

  // The weight of every target this subject uses: macro targets and detail modifiers.
  std::vector<WeightedTarget> targetWeights() const;
};

class AdultSampler {
public:
  // seed: in; withDetail: in, false leaves every detail modifier at 0 (macros only)
  explicit AdultSampler(std::uint64_t seed, bool withDetail = true);
  // distributions: in, replace the calibrated tables (for calibration and tests)
  AdultSampler(std::uint64_t seed, SexDistribution female, SexDistribution male,
               bool withDetail = true);

  // Subject number `index` of this seed, of the given sex.
  AdultSubject subject(int index, Sex sex) const;

private:
  std::uint64_t seed_;
  SexDistribution female_, male_;
  bool withDetail_;
};

} // namespace mensura::makehuman
