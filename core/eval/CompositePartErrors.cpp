#include "core/eval/CompositePartErrors.h"

#include <cmath>
#include <string>

namespace mensura::eval {

CompositePartErrors::CompositePartErrors(const Faces& faces, const MeasurementSet& set)
    : measurementCount_(static_cast<int>(set.measurements.size())) {
  MeasurementSet parts = set;
  parts.measurements.clear();
  for (std::size_t i = 0; i < set.measurements.size(); ++i) {
    const auto* composite = std::get_if<CompositeDefinition>(&set.measurements[i].shape);
    if (!composite) continue;
    for (std::size_t p = 0; p < composite->paths.size(); ++p) {
      MeasurementDefinition part;
      part.name = set.measurements[i].name + "#" + std::to_string(p);
      part.label = part.name;
      part.group = set.measurements[i].group;
      part.shape = composite->paths[p];
      parts.measurements.push_back(std::move(part));
      owners_.push_back(static_cast<int>(i));
    }
  }
  if (!owners_.empty()) parts_.emplace(faces, std::move(parts));
}

std::vector<std::optional<double>> CompositePartErrors::errors(const Vertices& predicted,
                                                               const Vertices& truth) const {
  std::vector<std::optional<double>> out(static_cast<std::size_t>(measurementCount_));
  if (!parts_) return out;
  const Eigen::VectorXd p = parts_->measureAll(predicted), t = parts_->measureAll(truth);
  for (std::size_t k = 0; k < owners_.size(); ++k) {
    auto& e = out[static_cast<std::size_t>(owners_[k])];
    e = e.value_or(0.0) + std::abs(p(Eigen::Index(k)) - t(Eigen::Index(k)));
  }
  return out;
}

} // namespace mensura::eval
