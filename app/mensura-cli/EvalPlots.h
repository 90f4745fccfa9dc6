#pragma once
// The charts and pictures of `mensura-cli eval --plots DIR` (VTK offscreen; needs a display):
// error per measurement per method (one chart per protocol), error against the input's
// Mahalanobis distance (every protocol), and the small-training-set picture strip.

#include "core/eval/EvaluationResult.h"
#include "core/eval/SmallTrainingSet.h"

#include <filesystem>
#include <string>
#include <vector>

namespace mensura::cli {

struct PlotFile {
  std::string caption;
  std::filesystem::path path;
};

// Writes the PNGs into `dir` (which must exist) and returns them in the order written.
std::vector<PlotFile> writeEvaluationPlots(const eval::EvaluationResult& result,
                                           const eval::SmallSetResult* small,
                                           const std::filesystem::path& dir);

} // namespace mensura::cli
