#pragma once
// How MakeHuman 1.x weights its macro targets (data/makehuman/PROVENANCE.md, "Macro weighting").
// Every macro slider is in [0,1]; each word of a macro target's file name has a factor computed
// from one slider, and the target's weight is the product of the factors of its words, e.g.
//   w("macrodetails/height/female-young-averagemuscle-maxweight-maxheight")
//     = female * young * averagemuscle * maxweight * maxheight.

#include <string>
#include <vector>

namespace mensura::makehuman {

// MakeHuman's macro sliders, all in [0,1], at MakeHuman's defaults.
struct MacroSettings {
  double gender = 0.5; // 0 female, 1 male
  double age = 0.5;    // 0 = 1 year, 0.5 = 25 years, 1 = 90 years
  double muscle = 0.5;
  double weight = 0.5;
  double height = 0.5;
  double proportions = 0.5; // 0 uncommon, 0.5 regular, 1 ideal
  double african = 1.0 / 3; // the three ethnic values are normalised to sum to 1
  double asian = 1.0 / 3;
  double caucasian = 1.0 / 3;
  double breastSize = 0.5; // cup
  double breastFirmness = 0.5;
};

// The age slider for an age in years, and back (piecewise linear: 1 y at 0, 25 y at 0.5, 90 y
// at 1).
double ageSliderFromYears(double years);
double yearsFromAgeSlider(double slider);

struct AgeFactors {
  double baby = 0, child = 0, young = 0, old = 0;
};
AgeFactors ageFactors(double ageSlider);

// Factors of the "min", middle and "max" words of a three-level slider (muscle, weight, height,
// proportions, cup, firmness): max = max(0, 2x-1), min = max(0, 1-2x), middle = 1 - max - min.
struct LevelFactors {
  double min = 0, middle = 0, max = 0;
};
LevelFactors levelFactors(double slider);

struct WeightedTarget {
  std::string name; // relative to the targets folder, without extension
  double weight = 0;
};

// Every macro target with a non-zero weight for `settings`: the ethnic targets
// (race*gender*age), "universal" (gender*age*muscle*weight), height (... * height), proportions
// (... * proportions) and the breast cup/firmness targets (female*age*muscle*weight*cup*firmness).
// Names whose middle word has no file in MakeHuman (averageheight, regularproportions,
// averagecup-averagefirmness) are not listed: they contribute nothing.
std::vector<WeightedTarget> macroTargetWeights(const MacroSettings& settings);

// True for the "universal-<gender>-<age>-averagemuscle-averageweight" targets, which MakeHuman
// ships as header-only files (the neutral shape is in the ethnic targets): a data folder may
// lack them without changing any body.
bool isNeutralMacroTarget(const std::string& name);

} // namespace mensura::makehuman
