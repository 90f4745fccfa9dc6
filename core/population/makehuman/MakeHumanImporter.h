#pragma once
// Imports a MakeHuman 1.x data folder as a registered training population: the hm08 `body`
// (13,380 vertices, quads triangulated, mm, y up, facing +z), N adults sampled by AdultSampler
// and built by weighting MakeHuman's targets as MakeHuman does, and the body measurement set
// defined on hm08 (landmarks, parts, measurements).

#include "core/common/Cancellation.h"
#include "core/model/TrainingSet.h"
#include "core/population/makehuman/AdultSampler.h"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mensura::makehuman {

struct MakeHumanImportOptions {
  std::filesystem::path dataDir; // holds base.obj and targets/
  int subjects = 100;
  std::uint64_t seed = 1;
  std::optional<Sex> sex;                            // unset: alternately female and male
  bool detailModifiers = true;                       // false: macro targets only
  std::function<void(int done, int total)> progress; // optional, on the calling thread
  CancellationToken cancel;                          // checked between subjects
};

struct MakeHumanImportReport {
  int targetsParsed = 0;
  double secondsLoading = 0;    // base mesh, measurement set and targets
  double secondsBuilding = 0;   // morphing and measuring the subjects
  std::vector<Sex> sexes;       // per subject
  Eigen::MatrixXd measurements; // subjects x set measurements, in mm
};

// The number of hm08 body vertices the landmarks are defined for.
inline constexpr int hm08BodyVertexCount = 13380;

// options: in; report: out, optional
// Throws InputError naming the file and the reason for a missing or malformed base.obj or
// target file, or a base mesh that is not hm08; Cancelled if cancelled;
// std::invalid_argument for subjects < 1 or past Limits::maxSubjects.
TrainingSet importMakeHuman(const MakeHumanImportOptions& options,
                            MakeHumanImportReport* report = nullptr);

} // namespace mensura::makehuman
