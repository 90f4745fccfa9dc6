#include "core/model/TargetContradictions.h"

#include <cstdio>

namespace mensura {

std::string TargetContradiction::describe(const Model& model, const TargetValues& targets) const {
  const auto& names = model.measurementSet.measurements;
  char text[400];
  std::snprintf(text, sizeof text,
                "%s %.1f mm is %.2f times %s %.1f mm, but in every training body it is at "
                "least %.2f times",
                names[std::size_t(larger)].name.c_str(), *targets[std::size_t(larger)],
                givenRatio, names[std::size_t(smaller)].name.c_str(),
                *targets[std::size_t(smaller)], smallestTrainingRatio);
  return text;
}

namespace {

// Heights, lengths (straight or along the surface) and girths: the families compared.
int familyOf(MeasurementKind kind) {
  switch (kind) {
  case MeasurementKind::Height: return 0;
  case MeasurementKind::Euclidean:
  case MeasurementKind::Geodesic: return 1;
  case MeasurementKind::Circumference:
  case MeasurementKind::Composite: return 2;
  case MeasurementKind::Mass: return 3; // the only one of its family: never compared
  }
  return -1;
}

} // namespace

std::vector<TargetContradiction> findTargetContradictions(const Model& model,
                                                          const TargetValues& targets) {
  const Eigen::MatrixXd& training = model.trainingMeasurements;
  std::vector<TargetContradiction> out;
  if (training.rows() == 0 || training.cols() != Eigen::Index(targets.size()) ||
      model.measurementSet.measurements.size() != targets.size())
    return out;
  for (std::size_t i = 0; i < targets.size(); ++i)
    for (std::size_t j = 0; j < targets.size(); ++j) {
      if (i == j || !targets[i] || !targets[j]) continue;
      const auto& m = model.measurementSet.measurements;
      if (familyOf(m[i].kind()) != familyOf(m[j].kind())) continue;
      const Eigen::ArrayXd smaller = training.col(Eigen::Index(i)).array();
      if ((smaller <= 0.0).any()) continue;
      const double ratio = (training.col(Eigen::Index(j)).array() / smaller).minCoeff();
      if (ratio < kOrderRatio) continue; // j is not clearly larger than i in every body
      const double given = *targets[j] / *targets[i];
      if (given <= 1.0 + (ratio - 1.0) / 4.0) out.push_back({int(i), int(j), ratio, given});
    }
  return out;
}

} // namespace mensura
