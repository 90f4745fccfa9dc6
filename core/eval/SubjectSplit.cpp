#include "core/eval/SubjectSplit.h"

#include "core/population/makehuman/Random.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mensura::eval {

SubjectSplit splitSubjects(int subjects, int training, int holdout, std::uint64_t seed) {
  if (subjects < 0 || training < 0 || holdout < 0)
    throw std::invalid_argument("splitSubjects: negative count");
  const int train = training > 0 ? training : subjects - holdout;
  if (train < 3 || train + holdout > subjects)
    throw std::invalid_argument("the set has " + std::to_string(subjects) + " subjects: too few to train on " +
                                std::to_string(std::max(train, 3)) + " and hold out " +
                                std::to_string(holdout));
  std::vector<int> order(static_cast<std::size_t>(subjects));
  std::iota(order.begin(), order.end(), 0);
  makehuman::Random random(seed);
  for (int i = subjects - 1; i > 0; --i) { // Fisher-Yates with the portable generator
    const int j = int(random.nextU64() % std::uint64_t(i + 1));
    std::swap(order[std::size_t(i)], order[std::size_t(j)]);
  }
  SubjectSplit split;
  split.holdout.assign(order.begin(), order.begin() + holdout);
  split.training.assign(order.begin() + holdout, order.begin() + holdout + train);
  std::sort(split.training.begin(), split.training.end());
  return split;
}

} // namespace mensura::eval
