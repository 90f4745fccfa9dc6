#include "core/model/Plausibility.h"

#include "core/mesh/MeshIntersections.h"
#include "core/model/Roughness.h"
#include "core/model/ShapeSpace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mensura {

namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

// Share (0-100) of the ascending `sorted` values below `value`; past the largest, 100 x value /
// the largest, so that "twice as rough as the roughest" reads 200.
double percentileOf(const Eigen::VectorXd& sorted, double value, bool beyond) {
  if (sorted.size() == 0) return 0.0;
  const auto below = std::lower_bound(sorted.begin(), sorted.end(), value) - sorted.begin();
  if (beyond && below == sorted.size() && sorted(sorted.size() - 1) > 0.0)
    return 100.0 * value / sorted(sorted.size() - 1);
  return 100.0 * double(below) / double(sorted.size());
}

} // namespace

bool Plausibility::plausible() const {
  return std::all_of(checks.begin(), checks.end(), [](const PlausibilityCheck& c) { return c.passed; });
}

std::vector<std::string> Plausibility::failures() const {
  std::vector<std::string> out;
  for (const PlausibilityCheck& c : checks)
    if (!c.passed) out.push_back(c.name + " (" + c.detail + ")");
  return out;
}

PlausibilityJudge::PlausibilityJudge(const Model& model, const ScaledBasis& basis)
    : model_(model), basis_(basis), topology_(model.faces, model.vertexCount()) {
  if (model.plausibility.vertexBend.size() != model.vertexCount())
    throw std::invalid_argument("PlausibilityJudge: the model has no plausibility reference");
  Vertices mean(model.vertexCount(), 3);
  asShapeVector(mean) = model.shapeSpace.mean;
  // A vertex the training bodies hardly bend may bend a little without being a fin: a floor of
  // a tenth of the median bend keeps flat regions from counting a millimetre as a fin.
  std::vector<float> bend(model.plausibility.vertexBend.begin(), model.plausibility.vertexBend.end());
  std::nth_element(bend.begin(), bend.begin() + long(bend.size() / 2), bend.end());
  bendFloor_ = bend.empty() ? 0.0 : 0.1 * double(bend[bend.size() / 2]);
  meanEdgeLength_.resize(topology_.edgeCount());
  for (int e = 0; e < topology_.edgeCount(); ++e)
    meanEdgeLength_(e) = (mean.row(topology_.edge(e)[0]) - mean.row(topology_.edge(e)[1])).norm();
}

Plausibility PlausibilityJudge::assess(const Vertices& vertices, const Eigen::VectorXd& values,
                                       const std::vector<MeasurementDefect>& defects) const {
  if (vertices.rows() != model_.vertexCount() || values.size() != model_.measurementCount() ||
      int(defects.size()) != model_.measurementCount())
    throw std::invalid_argument("PlausibilityJudge: the body does not fit the model");
  const PlausibilityReference& reference = model_.plausibility;
  Plausibility out;

  out.selfIntersections = int(intersectingTriangles(vertices, model_.faces, {}, 1000).size());
  for (int e = 0; e < topology_.edgeCount(); ++e)
    if (meanEdgeLength_(e) > 0.0)
      out.largestEdgeStretch = std::max(
          out.largestEdgeStretch,
          (vertices.row(topology_.edge(e)[0]) - vertices.row(topology_.edge(e)[1])).norm() /
              meanEdgeLength_(e));
  const Eigen::VectorXd bend = umbrellaMagnitudes(topology_, vertices);
  for (Eigen::Index v = 0; v < bend.size(); ++v) {
    const double ratio = bend(v) / std::max(double(reference.vertexBend(v)), bendFloor_);
    if (ratio > out.finRatio) {
      out.finRatio = ratio;
      out.finVertex = int(v);
    }
  }
  out.roughness = bend.squaredNorm();
  out.roughnessPercentile = percentileOf(reference.roughness, out.roughness, true);
  out.leadingMahalanobis = normalisedOfShape(model_.shapeSpace, basis_, vertices)
                               .head(reference.leadingComponents)
                               .norm();
  out.mahalanobisPercentile = percentileOf(reference.leadingMahalanobis, out.leadingMahalanobis, false);

  std::string broken;
  for (std::size_t i = 0; i < defects.size(); ++i)
    if (defects[i] != MeasurementDefect::None)
      broken += (broken.empty() ? "" : "; ") + model_.measurementSet.measurements[i].name + ": " +
                describe(defects[i]);
  out.checks.push_back({"girths are closed loops", broken.empty(), broken.empty() ? "all" : broken});
  out.checks.push_back({"no self-intersections", out.selfIntersections == 0,
                        format("%.0f intersecting triangle pairs", out.selfIntersections)});
  out.checks.push_back({"no fins", out.finRatio <= kFinRatio,
                        format("a vertex bent %.1f times as sharply as any training body there "
                               "(limit %.1f)", out.finRatio, kFinRatio)});
  const double roughest = model_.maxTrainingRoughness();
  out.checks.push_back({"roughness within the training range", out.roughness <= kRoughnessRatio * roughest,
                        format("%.2f times the roughest training body (limit %.2f)",
                               roughest > 0 ? out.roughness / roughest : 0.0, kRoughnessRatio)});
  anatomicalChecks(vertices, values, out);
  return out;
}

void PlausibilityJudge::anatomicalChecks(const Vertices& vertices, const Eigen::VectorXd& values,
                                         Plausibility& out) const {
  const MeasurementSet& set = model_.measurementSet;
  const auto value = [&](const char* name) -> std::optional<double> {
    const int i = set.indexOf(name);
    return i < 0 ? std::nullopt : std::optional<double>(values(i));
  };
  const auto height = [&](const char* landmark) -> std::optional<double> {
    const auto it = set.landmarks.find(landmark);
    if (it == set.landmarks.end()) return std::nullopt;
    return set.up.dot(vertices.row(it->second).transpose());
  };
  // a above b (landmark heights), when the set has both.
  const auto above = [&](const char* name, const char* a, const char* b) {
    const auto ha = height(a), hb = height(b);
    if (!ha || !hb) return;
    out.checks.push_back({name, *ha > *hb, format("%.1f mm above", *ha - *hb)});
  };
  above("crotch below the buttock point", "buttock_point_right", "crotch");
  above("neck above the shoulders (right)", "cervicale", "acromion_right");
  above("neck above the shoulders (left)", "cervicale", "acromion_left");
  // ANSUR II: the neck girth is at most 0.88 of the head's and 0.45 of the chest's.
  const auto smaller = [&](const char* name, const char* a, const char* b) {
    const auto va = value(a), vb = value(b);
    if (!va || !vb) return;
    out.checks.push_back({name, *va < *vb, format("%.0f mm against %.0f mm", *va, *vb)});
  };
  smaller("neck girth below the head's", "neck_circumference", "head_circumference");
  smaller("neck girth below the chest's", "neck_circumference", "chest_circumference");
  const auto sameLength = [&](const char* name, const char* upperLeft, const char* lowerLeft,
                              const char* upperRight, const char* lowerRight) {
    const auto ul = value(upperLeft), ll = value(lowerLeft), ur = value(upperRight),
               lr = value(lowerRight);
    if (!ul || !ll || !ur || !lr) return;
    const double left = *ul + *ll, right = *ur + *lr;
    const double share = std::abs(left - right) / std::max(left, right);
    out.checks.push_back({name, share <= kLimbLengthShare,
                          format("left %.0f mm, right %.0f mm", left, right)});
  };
  sameLength("legs of equal length", "upper_leg_length_left", "lower_leg_length_left",
             "upper_leg_length_right", "lower_leg_length_right");
  sameLength("arms of equal length", "upper_arm_length_left", "lower_arm_length_left",
             "upper_arm_length_right", "lower_arm_length_right");
}

} // namespace mensura
