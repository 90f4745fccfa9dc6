#pragma once
// A family of boundary manikins (core/model/BoundaryManikins.h) of a model's population,
// predicted and written: one mesh per body and a CSV of every body's key targets and of every
// measurement it achieved. `mensura-cli manikins` and the designer's manikin dialog both use it.

#include "core/common/Cancellation.h"
#include "core/fit/Predictor.h"
#include "core/model/BoundaryManikins.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mensura {

struct ManikinRequest {
  std::vector<int> keys; // measurement indices of the model
  double coverage = 0.95;
  ManikinLayout layout = ManikinLayout::AxisEnds;
};

struct Manikin {
  std::string name; // "axis 1 +", "corner + - + +"
  Targets targets;  // the key measurements set, the rest inferred
  PredictionResult result;
};

// The family's targets, from the model's measurement Gaussian of the keys (the training
// population). Throws std::invalid_argument for bad keys or coverage (message for people).
ManikinFamily manikinTargets(const Model& model, const ManikinRequest& request);

// Predicts every body of the family. progress(done, total) after each; cancel is polled.
std::vector<Manikin> predictManikins(const Predictor& predictor, const ManikinRequest& request,
                                     const std::function<void(int, int)>& progress = {},
                                     const CancellationToken& cancel = {});

// Writes manikin-01.<format>, ... and manikins.csv into `folder` (created); format "ply" or
// "obj". Returns the files written. Throws InputError naming the file on an OS error.
std::vector<std::filesystem::path> writeManikins(const std::filesystem::path& folder,
                                                 const Model& model,
                                                 const std::vector<Manikin>& manikins,
                                                 const ManikinRequest& request,
                                                 const std::string& format = "ply");

} // namespace mensura
