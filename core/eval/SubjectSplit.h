#pragma once
// Which registered subjects train the model and which are held out as the `real` protocol's
// ground truth: a seeded shuffle, so a seed always gives the same split of the same set and the
// training subjects never include a held-out one.

#include <cstdint>
#include <vector>

namespace mensura::eval {

struct SubjectSplit {
  std::vector<int> training; // subject indices, ascending
  std::vector<int> holdout;  // subject indices, in the shuffled order
};

// subjects: in, how many the set has; training: in, how many train (0 = all that are not held
// out); holdout: in, how many are held out (>= 0). Throws std::invalid_argument when the set is
// too small for training + holdout, or fewer than 3 would train.
SubjectSplit splitSubjects(int subjects, int training, int holdout, std::uint64_t seed);

} // namespace mensura::eval
