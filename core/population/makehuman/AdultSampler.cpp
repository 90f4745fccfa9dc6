#include "core/population/makehuman/AdultSampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace mensura::makehuman {

const char* toString(Sex sex) {
  return sex == Sex::Male ? "male" : "female";
}

const std::vector<DetailModifier>& detailModifiers() {
  static const std::vector<DetailModifier> modifiers = [] {
    std::vector<DetailModifier> m;
    // MakeHuman's measurement modifiers: each changes one girth or length locally.
    for (const char* name :
         {"neck-circ",       "neck-height", "upperarm-circ",    "upperarm-length",
          "lowerarm-length", "wrist-circ",  "frontchest-dist",  "bust-circ",
          "underbust-circ",  "waist-circ",  "napetowaist-dist", "waisttohip-dist",
          "shoulder-dist",   "hips-circ",   "upperleg-height",  "thigh-circ",
          "lowerleg-height", "calf-circ",   "knee-circ",        "ankle-circ"})
      m.push_back({std::string("measure-") + name, {std::string("measure/measure-") + name}});
    // Regional modifiers for local shape (belly, buttocks, back, fat on the limbs).
    m.push_back({"stomach-pregnant", {"stomach/stomach-pregnant"}});
    m.push_back({"buttocks-volume", {"buttocks/buttocks-volume"}});
    m.push_back({"torso-vshape", {"torso/torso-vshape"}});
    m.push_back({"torso-muscle-pectoral", {"torso/torso-muscle-pectoral"}});
    m.push_back({"hip-scale-depth", {"hip/hip-scale-depth"}});
    for (const char* limb : {"upperarm-fat", "upperleg-fat", "lowerleg-fat", "foot-scale"})
      m.push_back({limb, {std::string("armslegs/r-") + limb, std::string("armslegs/l-") + limb}});
    return m;
  }();
  return modifiers;
}

namespace {

struct Calibrated {
  const char* name;
  double femaleMean, femaleSd, maleMean, maleSd;
};

// Means and SDs of the sliders, per sex. Found with a throw-away calibration program (Gauss-
// Newton on the means and non-negative least squares on the variances, through the Jacobian of
// the measurements with respect to the sliders, then 300 sampled bodies per sex per round, six
// rounds) so that 14 measurements of the sampled bodies, taken with hm08MeasurementSet, match
// ANSUR II per sex in mean and covariance: stature, crotch height, chest, waist, buttock, neck,
// thigh, calf, biceps (flexed in ANSUR) and wrist circumference, biacromial breadth,
// acromion-radiale and radiale-stylion length, foot length. Priors kept the sliders near
// MakeHuman's defaults and the modifiers that no such measurement sees near 0 +- 0.12.
// After a check on 500 men the male neck modifier's mean was lowered by hand (-0.198 to -0.47;
// the neck was 2.7% large). MakeHuman's default young adults are slimmer than US Army
// personnel, hence weight near 0.8-0.9 and longer upper arms (its humerus is short for its
// stature).
// clang-format off
constexpr Calibrated calibrated[] = {
    // name                       female          male
    //                            mean    sd      mean    sd
    {"muscle",                    0.258, 0.060,  0.493, 0.224},
    {"weight",                    0.763, 0.147,  0.900, 0.060},
    {"height",                    0.536, 0.040,  0.551, 0.025},
    {"proportions",               0.349, 0.000,  0.427, 0.000},
    {"breastSize",                0.572, 0.059,  0.500, 0.000},
    {"measure-neck-circ",         0.185, 0.163, -0.470, 0.000},
    {"measure-neck-height",      -0.010, 0.000, -0.001, 0.142},
    {"measure-upperarm-circ",     0.348, 0.500,  0.141, 0.427},
    {"measure-upperarm-length",   0.800, 0.218,  0.600, 0.224},
    {"measure-lowerarm-length",   0.478, 0.176,  0.328, 0.143},
    {"measure-wrist-circ",        0.089, 0.000, -0.032, 0.000},
    {"measure-frontchest-dist",   0.000, 0.120,  0.001, 0.120},
    {"measure-bust-circ",         0.040, 0.468,  0.090, 0.218},
    {"measure-underbust-circ",    0.000, 0.500,  0.073, 0.500},
    {"measure-waist-circ",       -0.126, 0.500,  0.069, 0.500},
    {"measure-napetowaist-dist", -0.020, 0.000, -0.005, 0.100},
    {"measure-waisttohip-dist",  -0.020, 0.000, -0.004, 0.094},
    {"measure-shoulder-dist",    -0.345, 0.400,  0.006, 0.289},
    {"measure-hips-circ",        -0.216, 0.500, -0.121, 0.000},
    {"measure-upperleg-height",   0.058, 0.000, -0.219, 0.000},
    {"measure-thigh-circ",        0.311, 0.500,  0.279, 0.500},
    {"measure-lowerleg-height",   0.048, 0.092, -0.155, 0.314},
    {"measure-calf-circ",         0.002, 0.192, -0.034, 0.129},
    {"measure-knee-circ",         0.000, 0.125,  0.000, 0.113},
    {"measure-ankle-circ",        0.001, 0.120,  0.000, 0.120},
    {"stomach-pregnant",         -0.005, 0.238,  0.002, 0.123},
    {"buttocks-volume",          -0.007, 0.148, -0.004, 0.045},
    {"torso-vshape",             -0.034, 0.049,  0.001, 0.168},
    {"torso-muscle-pectoral",     0.000, 0.120,  0.000, 0.120},
    {"hip-scale-depth",          -0.004, 0.350,  0.008, 0.350},
    {"upperarm-fat",              0.021, 0.163,  0.008, 0.034},
    {"upperleg-fat",              0.009, 0.301,  0.009, 0.231},
    {"lowerleg-fat",              0.000, 0.120,  0.000, 0.120},
    {"foot-scale",                0.280, 0.113,  0.016, 0.115},
};
// clang-format on

TruncatedNormal calibratedSlider(const std::string& name, Sex sex, double lo, double hi) {
  for (const Calibrated& c : calibrated)
    if (name == c.name)
      return sex == Sex::Male ? TruncatedNormal{c.maleMean, c.maleSd, lo, hi}
                              : TruncatedNormal{c.femaleMean, c.femaleSd, lo, hi};
  throw std::logic_error("no calibrated distribution for '" + name + "'");
}

SexDistribution makeDistribution(Sex sex) {
  SexDistribution d;
  // Not calibrated: a little androgyny, working-age adults (ANSUR II: 17-58 y, mean 30), any
  // ethnic mix (uniform on the simplex), breast firmness around MakeHuman's default.
  d.gender = sex == Sex::Male ? TruncatedNormal{1.0, 0.04, 0.85, 1.0}
                              : TruncatedNormal{0.0, 0.04, 0.0, 0.15};
  d.ageYears = {33.0, 11.0, 18.0, 70.0};
  d.breastFirmness = {0.5, 0.15, 0.0, 1.0};
  d.ethnicConcentration = 1.0;
  d.muscle = calibratedSlider("muscle", sex, 0.0, 1.0);
  d.weight = calibratedSlider("weight", sex, 0.0, 1.0);
  d.height = calibratedSlider("height", sex, 0.0, 1.0);
  d.proportions = calibratedSlider("proportions", sex, 0.0, 1.0);
  d.breastSize = calibratedSlider("breastSize", sex, 0.0, 1.0);
  for (const DetailModifier& m : detailModifiers())
    d.modifiers.push_back(calibratedSlider(m.name, sex, -1.0, 1.0));
  return d;
}

std::uint64_t mix(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed ^ (index * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double draw(Random& random, const TruncatedNormal& d) {
  if (d.sd <= 0.0) return std::clamp(d.mean, d.lo, d.hi);
  return random.truncatedNormal(d.mean, d.sd, d.lo, d.hi);
}

// Gamma(alpha, 1) for alpha >= 1 (Marsaglia-Tsang) or < 1 (boosted), for the Dirichlet.
double gamma(Random& random, double alpha) {
  if (alpha < 1.0) return gamma(random, alpha + 1.0) * std::pow(random.uniform(), 1.0 / alpha);
  const double d = alpha - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double x = 0, v = 0;
    do {
      x = random.normal();
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = random.uniform();
    if (u < 1.0 - 0.0331 * x * x * x * x) return d * v;
    if (std::log(u) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v;
  }
}

} // namespace

const SexDistribution& adultDistribution(Sex sex) {
  static const SexDistribution female = makeDistribution(Sex::Female);
  static const SexDistribution male = makeDistribution(Sex::Male);
  return sex == Sex::Male ? male : female;
}

std::vector<WeightedTarget> AdultSubject::targetWeights() const {
  std::vector<WeightedTarget> weights = macroTargetWeights(macros);
  const std::vector<DetailModifier>& modifiers = detailModifiers();
  for (std::size_t k = 0; k < modifiers.size() && k < modifierValues.size(); ++k) {
    const double v = modifierValues[k];
    if (v == 0.0) continue;
    for (const std::string& target : modifiers[k].targets)
      weights.push_back(v < 0 ? WeightedTarget{target + "-" + modifiers[k].minSuffix, -v}
                              : WeightedTarget{target + "-" + modifiers[k].maxSuffix, v});
  }
  return weights;
}

AdultSampler::AdultSampler(std::uint64_t seed, bool withDetail)
    : AdultSampler(seed, adultDistribution(Sex::Female), adultDistribution(Sex::Male), withDetail) {
}

AdultSampler::AdultSampler(std::uint64_t seed, SexDistribution female, SexDistribution male,
                           bool withDetail)
    : seed_(seed), female_(std::move(female)), male_(std::move(male)), withDetail_(withDetail) {
  for (const SexDistribution* d : {&female_, &male_})
    if (d->modifiers.size() != detailModifiers().size())
      throw std::invalid_argument("AdultSampler: one distribution per detail modifier needed");
}

AdultSubject AdultSampler::subject(int index, Sex sex) const {
  const SexDistribution& d = sex == Sex::Male ? male_ : female_;
  Random random(mix(seed_, static_cast<std::uint64_t>(index)));
  AdultSubject s;
  s.sex = sex;
  // Always the same draws in the same order, so one setting's table does not shift another's.
  s.macros.gender = draw(random, d.gender);
  s.ageYears = draw(random, d.ageYears);
  s.macros.age = ageSliderFromYears(s.ageYears);
  s.macros.muscle = draw(random, d.muscle);
  s.macros.weight = draw(random, d.weight);
  s.macros.height = draw(random, d.height);
  s.macros.proportions = draw(random, d.proportions);
  const double breastSize = draw(random, d.breastSize);
  const double breastFirmness = draw(random, d.breastFirmness);
  if (sex == Sex::Female) {
    s.macros.breastSize = breastSize;
    s.macros.breastFirmness = breastFirmness;
  }
  double race[3];
  double sum = 0;
  for (double& r : race)
    sum += (r = gamma(random, d.ethnicConcentration));
  s.macros.african = race[0] / sum;
  s.macros.asian = race[1] / sum;
  s.macros.caucasian = race[2] / sum;
  s.modifierValues.assign(detailModifiers().size(), 0.0);
  for (std::size_t k = 0; k < s.modifierValues.size(); ++k) {
    const double v = draw(random, d.modifiers[k]);
    if (withDetail_) s.modifierValues[k] = v;
  }
  return s;
}

} // namespace mensura::makehuman
