#pragma once
// A measurement, frozen at the current shape, as the segments the energies of paper §4 are built
// from. Every endpoint is a convex combination of at most two mesh vertices, so the optimiser
// can differentiate through it with the combinatorics (paths, hulls) held fixed.

#include "core/measure/MeasurementDefect.h"
#include "core/mesh/TriangleMesh.h"

#include <optional>
#include <utility>
#include <vector>

namespace mensura {

// Sparse gradient of one measurement: d value / d V[vertex]; Measurer and the core/measure
// functions return it sorted by vertex with one entry per vertex.
using VertexGradient = std::vector<std::pair<int, Eigen::Vector3d>>;

// (1 - t) * V[a] + t * V[b]; a vertex itself has a == b and t == 0.
struct SurfacePoint {
  int a = 0;
  int b = 0;
  double t = 0.0;

  Eigen::Vector3d position(const Vertices& v) const {
    return (1.0 - t) * v.row(a).transpose() + t * v.row(b).transpose();
  }
};

struct Segment {
  SurfacePoint from;
  SurfacePoint to;
};

struct Linearisation {
  std::vector<Segment> segments;
  // Set for heights: a segment's length is |axis . (to - from)|, else the Euclidean length.
  std::optional<Eigen::Vector3d> axis;
  double value = 0.0; // the measurement: the sum of the segment lengths at linearisation time
  // Heights to the floor: the floor is whichever vertex is lowest, so a deformation that keeps
  // the segment's own bottom vertex in place can still lower the floor under a neighbour and
  // change the height. These are the other vertices near the floor (kFloorBand), which the
  // energies keep from passing below the bottom vertex; empty otherwise. Not part of value.
  std::vector<int> floorGuard;
  // Set when the value is not the quantity the measurement names (a girth whose slice is not
  // one closed loop through its point); the segments are still those of the value.
  MeasurementDefect defect = MeasurementDefect::None;

  double segmentLength(const Segment& s, const Vertices& v) const {
    const Eigen::Vector3d d = s.to.position(v) - s.from.position(v);
    return axis ? std::abs(axis->dot(d)) : d.norm();
  }
};

} // namespace mensura
