#include "core/population/makehuman/MacroWeights.h"

#include <algorithm>
#include <array>
#include <utility>

namespace mensura::makehuman {

double ageSliderFromYears(double years) {
  return years < 25.0 ? (years - 1.0) / 48.0 : 0.5 + (years - 25.0) / 130.0;
}

double yearsFromAgeSlider(double slider) {
  return slider < 0.5 ? 1.0 + 48.0 * slider : 25.0 + 130.0 * (slider - 0.5);
}

AgeFactors ageFactors(double a) {
  AgeFactors f;
  if (a < 0.5) {
    // 5.333 and 3.2 are MakeHuman's constants as written there (not 16/3).
    f.baby = std::max(0.0, 1.0 - 5.333 * a);
    f.young = std::max(0.0, 3.2 * (a - 0.1875));
    f.child = std::max(0.0, std::min(1.0, 5.333 * a) - f.young);
    f.old = 0.0;
  } else {
    f.old = 2.0 * a - 1.0;
    f.young = 1.0 - f.old;
  }
  return f;
}

LevelFactors levelFactors(double x) {
  LevelFactors f;
  f.max = std::max(0.0, 2.0 * x - 1.0);
  f.min = std::max(0.0, 1.0 - 2.0 * x);
  f.middle = 1.0 - std::max(f.max, f.min);
  return f;
}

namespace {

using Word = std::pair<std::string, double>;

std::vector<Word> nonZero(std::vector<Word> words) {
  std::erase_if(words, [](const Word& w) { return w.second == 0.0; });
  return words;
}

std::vector<Word> levelWords(double slider, const std::string& suffix, bool withMiddle) {
  const LevelFactors f = levelFactors(slider);
  std::vector<Word> words{{"min" + suffix, f.min}, {"max" + suffix, f.max}};
  if (withMiddle) words.insert(words.begin() + 1, {"average" + suffix, f.middle});
  return nonZero(std::move(words));
}

} // namespace

std::vector<WeightedTarget> macroTargetWeights(const MacroSettings& s) {
  const std::vector<Word> genders = nonZero({{"female", 1.0 - s.gender}, {"male", s.gender}});
  const AgeFactors af = ageFactors(s.age);
  const std::vector<Word> ages =
      nonZero({{"baby", af.baby}, {"child", af.child}, {"young", af.young}, {"old", af.old}});
  // Proportions and breast targets have no baby files; the baby factor is dropped there.
  std::vector<Word> agesNoBaby = ages;
  std::erase_if(agesNoBaby, [](const Word& w) { return w.first == "baby"; });
  const std::vector<Word> muscles = levelWords(s.muscle, "muscle", true);
  const std::vector<Word> weights = levelWords(s.weight, "weight", true);
  const std::vector<Word> heights = levelWords(s.height, "height", false);
  const LevelFactors pf = levelFactors(s.proportions);
  const std::vector<Word> proportions =
      nonZero({{"uncommonproportions", pf.min}, {"idealproportions", pf.max}});
  const std::vector<Word> cups = levelWords(s.breastSize, "cup", true);
  const std::vector<Word> firmnesses = levelWords(s.breastFirmness, "firmness", true);

  double raceSum = s.african + s.asian + s.caucasian;
  const bool noRace = !(raceSum > 0.0);
  if (noRace) raceSum = 3.0;
  const std::vector<Word> races = nonZero({{"african", (noRace ? 1.0 : s.african) / raceSum},
                                           {"asian", (noRace ? 1.0 : s.asian) / raceSum},
                                           {"caucasian", (noRace ? 1.0 : s.caucasian) / raceSum}});

  std::vector<WeightedTarget> out;
  const std::string macro = "macrodetails/";
  for (const Word& g : genders)
    for (const Word& a : ages) {
      for (const Word& r : races)
        out.push_back(
            {macro + r.first + "-" + g.first + "-" + a.first, r.second * g.second * a.second});
      for (const Word& m : muscles)
        for (const Word& w : weights) {
          const std::string stem = g.first + "-" + a.first + "-" + m.first + "-" + w.first;
          const double base = g.second * a.second * m.second * w.second;
          out.push_back({macro + "universal-" + stem, base});
          for (const Word& h : heights)
            out.push_back({macro + "height/" + stem + "-" + h.first, base * h.second});
        }
    }
  for (const Word& g : genders)
    for (const Word& a : agesNoBaby)
      for (const Word& m : muscles)
        for (const Word& w : weights) {
          const std::string stem = g.first + "-" + a.first + "-" + m.first + "-" + w.first;
          const double base = g.second * a.second * m.second * w.second;
          for (const Word& p : proportions)
            out.push_back({macro + "proportions/" + stem + "-" + p.first, base * p.second});
          if (g.first != "female") continue; // breast targets exist for women only
          for (const Word& c : cups)
            for (const Word& f : firmnesses) {
              if (c.first == "averagecup" && f.first == "averagefirmness") continue;
              out.push_back(
                  {"breast/" + stem + "-" + c.first + "-" + f.first, base * c.second * f.second});
            }
        }
  return out;
}

bool isNeutralMacroTarget(const std::string& name) {
  const std::string prefix = "macrodetails/universal-";
  const std::string suffix = "-averagemuscle-averageweight";
  return name.starts_with(prefix) && name.ends_with(suffix);
}

} // namespace mensura::makehuman
