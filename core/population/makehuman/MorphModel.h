#pragma once
// The base body and the morph targets parsed from a MakeHuman data folder: each target is read
// once, kept sparse, and combined per body as  v = base + sum_k w_k * target_k.

#include "core/population/makehuman/BaseMesh.h"
#include "core/population/makehuman/MacroWeights.h"
#include "core/population/makehuman/MorphTarget.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mensura::makehuman {

class MorphModel {
public:
  // dataDir: in, a MakeHuman 1.x data folder (base.obj and targets/). Reads base.obj only.
  explicit MorphModel(std::filesystem::path dataDir);

  const BaseMesh& base() const { return base_; }
  const std::filesystem::path& dataDir() const { return dataDir_; }

  // Parses every named target not parsed yet (names relative to targets/, no extension, either
  // ".target" or ".target.gz"). Returns the names that have no file; they stay unloaded.
  // Throws InputError for a file that exists but cannot be read or parsed.
  std::vector<std::string> load(const std::vector<std::string>& names);

  bool has(const std::string& name) const { return targets_.count(name) != 0; }
  int targetCount() const { return static_cast<int>(targets_.size()); }

  // The body for these weights, in mm. Names that are not loaded contribute nothing (load()
  // reported them as missing).
  Vertices morph(const std::vector<WeightedTarget>& weights) const;

private:
  std::filesystem::path dataDir_;
  BaseMesh base_;
  std::map<std::string, MorphTarget> targets_;
};

} // namespace mensura::makehuman
