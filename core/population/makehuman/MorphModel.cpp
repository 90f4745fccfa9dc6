#include "core/population/makehuman/MorphModel.h"

#include "core/common/InputError.h"

#include <utility>

namespace mensura::makehuman {

MorphModel::MorphModel(std::filesystem::path dataDir)
    : dataDir_(std::move(dataDir)), base_(readBaseMesh(dataDir_ / "base.obj")) {}

std::vector<std::string> MorphModel::load(const std::vector<std::string>& names) {
  std::vector<std::string> missing;
  for (const std::string& name : names) {
    if (has(name)) continue;
    const std::filesystem::path file = findTargetFile(dataDir_ / "targets", name);
    if (file.empty()) {
      missing.push_back(name);
      continue;
    }
    targets_.emplace(name, readMorphTarget(file, base_.body.vertexCount()));
  }
  return missing;
}

Vertices MorphModel::morph(const std::vector<WeightedTarget>& weights) const {
  Vertices v = base_.body.vertices;
  for (const WeightedTarget& w : weights) {
    const auto it = targets_.find(w.name);
    if (it == targets_.end() || w.weight == 0.0) continue;
    const double scale = w.weight * millimetresPerUnit;
    const MorphTarget& t = it->second;
    for (std::size_t k = 0; k < t.indices.size(); ++k)
      v.row(t.indices[k]) += scale * t.offsets[k].cast<double>().transpose();
  }
  return v;
}

} // namespace mensura::makehuman
