#include "core/model/LandmarkTriangles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <variant>

namespace mensura {

std::vector<LandmarkTriangle> landmarkTriangles(const Model& model) {
  const auto& ms = model.measurementSet.measurements;
  const Eigen::MatrixXd& training = model.trainingMeasurements;
  if (training.rows() == 0 || training.cols() != Eigen::Index(ms.size())) return {};
  // Each straight-line measurement by its pair of landmark vertices.
  std::map<std::pair<int, int>, int> byEnds;
  for (std::size_t i = 0; i < ms.size(); ++i)
    if (const auto* e = std::get_if<EuclideanDefinition>(&ms[i].shape))
      byEnds.emplace(std::minmax(e->from, e->to), int(i));
  const auto side = [&](int a, int b) {
    const auto it = byEnds.find(std::minmax(a, b));
    return it == byEnds.end() ? -1 : it->second;
  };
  std::set<int> landmarks;
  for (const auto& [ends, index] : byEnds) landmarks.insert({ends.first, ends.second});
  std::vector<LandmarkTriangle> out;
  for (const auto& [ends, longest] : byEnds)
    for (const int apex : landmarks) { // a landmark joined to both ends closes a triangle
      if (apex == ends.first || apex == ends.second) continue;
      LandmarkTriangle t;
      t.longest = longest;
      t.others = {side(ends.first, apex), side(apex, ends.second)};
      if (t.others[0] < 0 || t.others[1] < 0) continue;
      // Only a side that is the longest in some training body can be too long: for the others
      // "flatter than any training body" says only that the row is outside the training sizes
      // (an upper arm 7 mm longer against sleeve + lower arm than any of 80 bodies had), and
      // moving its targets would miss them for nothing.
      const Eigen::ArrayXd others =
          training.col(t.others[0]).array().max(training.col(t.others[1]).array());
      if (!(training.col(longest).array() >= others).any()) continue;
      t.flattest = std::min(
          (training.col(longest) - training.col(t.others[0]) - training.col(t.others[1])).maxCoeff(),
          0.0);
      out.push_back(t);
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
      const int twin = model.measurementSet.otherSideOf(index);
      if (twin >= 0 && targets[std::size_t(twin)] && *targets[std::size_t(twin)] == before)
        adjust(twin, sign * share, reason);
    }
  }
  return out;
}

} // namespace mensura
