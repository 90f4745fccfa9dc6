#include "core/model/LandmarkTriangles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <variant>

namespace mensura {

namespace {

// "x_left" <-> "x_right"; "" for a name without a side.
std::string mirrorName(const std::string& name) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"_left", "_right"},
                                 std::pair<std::string, std::string>{"_right", "_left"}})
    if (name.size() > from.size() && name.compare(name.size() - from.size(), from.size(), from) == 0)
      return name.substr(0, name.size() - from.size()) + to;
  return "";
}

} // namespace

std::vector<LandmarkTriangle> landmarkTriangles(const Model& model) {
  const auto& ms = model.measurementSet.measurements;
  const Eigen::MatrixXd& training = model.trainingMeasurements;
  // Each straight-line measurement by its pair of landmark vertices.
  std::map<std::pair<int, int>, int> byEnds;
  for (std::size_t i = 0; i < ms.size(); ++i)
    if (const auto* e = std::get_if<EuclideanDefinition>(&ms[i].shape))
      byEnds.emplace(std::minmax(e->from, e->to), int(i));
  const auto side = [&](int a, int b) {
    const auto it = byEnds.find(std::minmax(a, b));
    return it == byEnds.end() ? -1 : it->second;
  };
  std::vector<LandmarkTriangle> out;
  for (const auto& [ends, longest] : byEnds) {
    std::vector<int> apexes; // landmarks joined to both ends
    for (const auto& [other, index] : byEnds) {
      for (const int apex : {other.first, other.second}) {
        if (apex == ends.first || apex == ends.second) continue;
        if (side(ends.first, apex) >= 0 && side(apex, ends.second) >= 0 &&
            std::find(apexes.begin(), apexes.end(), apex) == apexes.end())
          apexes.push_back(apex);
      }
    }
    for (const int apex : apexes) {
      LandmarkTriangle t;
      t.longest = longest;
      t.others = {side(ends.first, apex), side(apex, ends.second)};
      if (training.rows() == 0 || training.cols() != Eigen::Index(ms.size())) continue;
      t.flattest = (training.col(longest) - training.col(t.others[0]) - training.col(t.others[1]))
                       .maxCoeff();
      t.flattest = std::min(t.flattest, 0.0);
      out.push_back(t);
    }
  }
  return out;
}

std::vector<TargetAdjustment> fitTargetsToTriangles(const Model& model,
                                                    const std::vector<LandmarkTriangle>& triangles,
                                                    std::vector<std::optional<double>>& targets) {
  const auto& ms = model.measurementSet.measurements;
  std::vector<TargetAdjustment> out;
  const auto adjust = [&](int i, double delta, const std::string& reason) {
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& a) { return a.measurement == i; });
    if (it == out.end()) it = out.insert(out.end(), {i, *targets[std::size_t(i)], 0.0, reason});
    *targets[std::size_t(i)] += delta;
    it->fitted = *targets[std::size_t(i)];
  };
  for (const LandmarkTriangle& t : triangles) {
    const auto& l = targets[std::size_t(t.longest)];
    const auto& a = targets[std::size_t(t.others[0])];
    const auto& b = targets[std::size_t(t.others[1])];
    if (!l || !a || !b) continue;
    const double excess = *l - *a - *b - t.flattest;
    if (!(excess > 0.0)) continue;
    char reason[300];
    std::snprintf(reason, sizeof reason,
                  "%s %.1f mm exceeds %s + %s (%.1f + %.1f mm), sides of one triangle, by %.1f mm; "
                  "the training bodies' flattest is %.1f mm",
                  ms[std::size_t(t.longest)].name.c_str(), *l, ms[std::size_t(t.others[0])].name.c_str(),
                  ms[std::size_t(t.others[1])].name.c_str(), *a, *b, *l - *a - *b, t.flattest);
    const double share = excess / 3.0;
    for (const auto& [index, sign] : {std::pair{t.longest, -1.0}, std::pair{t.others[0], 1.0},
                                      std::pair{t.others[1], 1.0}}) {
      const double before = *targets[std::size_t(index)];
      adjust(index, sign * share, reason);
      // The twin on the other side, given alike, stays alike.
      const std::string twin = mirrorName(ms[std::size_t(index)].name);
      for (std::size_t j = 0; j < ms.size(); ++j)
        if (!twin.empty() && ms[j].name == twin && targets[j] && *targets[j] == before)
          adjust(int(j), sign * share, reason);
    }
  }
  return out;
}

} // namespace mensura
