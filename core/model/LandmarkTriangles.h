#pragma once
// Three straight-line measurements between three landmarks are the sides of one triangle
// (acromion - radiale - stylion: upper arm length, lower arm length and the sleeve outseam),
// and no body has one side longer than the other two together. Tape and caliper readings can:
// in ANSUR II the sleeve outseam exceeds upper + lower arm length on 1 man in 8, by up to 22 mm.
// Fitting such targets exactly folds the body at the elbow. Instead the three targets move by
// equal shares to the flattest triangle the training bodies have, and the prediction reports the
// targets it fitted instead of the given ones.

#include "core/model/Model.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace mensura {

struct LandmarkTriangle {
  int longest = -1;               // the side that must not exceed
  std::array<int, 2> others{};    // the sum of these two, by more than
  double flattest = 0.0;          // max over the training bodies of longest - others (<= 0)
};

// model: in, with its training measurements. Each triangle of the model's Euclidean
// measurements, once with each side that is the longest of the three in some training body
// (for an arm: the sleeve outseam only).
std::vector<LandmarkTriangle> landmarkTriangles(const Model& model);

struct TargetAdjustment {
  int measurement = -1;
  double given = 0.0;  // mm
  double fitted = 0.0; // mm: what the prediction aims at instead
  std::string reason;  // for reports: which triangle, by how much
};

// targets: in/out, model order, nullopt = not given. Where the given sides of a triangle are
// flatter than `flattest`, moves each by a third of the excess (the least change that closes
// it); a given mirror of a moved side (its _left / _right twin with the same value) moves with
// it, so that the body stays symmetric. Returns one entry per target moved, empty if none.
std::vector<TargetAdjustment> fitTargetsToTriangles(const Model& model,
                                                    const std::vector<LandmarkTriangle>& triangles,
                                                    std::vector<std::optional<double>>& targets);

} // namespace mensura
