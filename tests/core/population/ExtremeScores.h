#pragma once
// The +-3 SD bodies the synthetic fitter must handle, shared by SynthPopulationTest and
// SynthTemplateLandmarksTest: every ANSUR standard score at +-3 for lengths and girths, in the
// combinations that bring limbs together (short and heavy) or thin them (tall and slender),
// plus the all-large and all-small bodies.

#include "core/population/AnsurStatistics.h"

#include <Eigen/Core>

#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace mensura::testing {

// out: (name, standard scores in ansurStatisticsColumns() order) of each extreme body.
inline std::vector<std::pair<std::string, Eigen::VectorXd>> extremeScores() {
  const auto& columns = ansurStatisticsColumns();
  const auto isGirth = [](const std::string& c) {
    return c.find("circumference") != std::string::npos || c.find("breadth") != std::string::npos ||
           c.find("depth") != std::string::npos;
  };
  std::vector<std::pair<std::string, Eigen::VectorXd>> out;
  for (const auto& [name, length, girth] :
       {std::tuple{"short and heavy", -3.0, 3.0}, std::tuple{"tall and slender", 3.0, -3.0},
        std::tuple{"large", 3.0, 3.0}, std::tuple{"small", -3.0, -3.0}}) {
    Eigen::VectorXd z(Eigen::Index(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c)
      z[Eigen::Index(c)] = isGirth(columns[c]) ? girth : length;
    out.emplace_back(name, z);
  }
  return out;
}

} // namespace mensura::testing
