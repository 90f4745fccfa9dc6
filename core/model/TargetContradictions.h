#pragma once
// Targets that cannot belong to one person: a crotch height of 1400 mm with a stature of
// 1500 mm, a neck girth near the chest girth. Judged against the model's own training bodies,
// so that the test follows the population and needs no list of rules: for two measurements of
// one family (heights, lengths, girths) that every training body orders by a clear margin (the
// larger at least kOrderRatio times the smaller), the given pair contradicts when it closes
// more than three quarters of the smallest gap any training body has (larger / smaller <=
// 1 + (that ratio - 1) / 4), reversed orders included. Measurements of different families are
// not compared: a big calf beside a short arm is a person the population lacks, not an error
// (ANSUR II has such people).

#include "core/model/Model.h"

#include <optional>
#include <string>
#include <vector>

namespace mensura {

using TargetValues = std::vector<std::optional<double>>; // = Targets (core/fit/Prediction.h)

struct TargetContradiction {
  int smaller = -1; // the measurement every training body has clearly smaller
  int larger = -1;  // than this one
  double smallestTrainingRatio = 0.0; // min over training bodies of larger / smaller
  double givenRatio = 0.0;            // larger / smaller of the targets
  std::string describe(const Model& model, const TargetValues& targets) const; // for messages
};

inline constexpr double kOrderRatio = 1.25;

// model: in, with its training measurements; targets: in, model order, nullopt = not given.
// Returns every contradicting pair of given targets (empty when they can be one person's).
std::vector<TargetContradiction> findTargetContradictions(const Model& model,
                                                          const TargetValues& targets);

} // namespace mensura
