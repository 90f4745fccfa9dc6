#pragma once
// Measures every measurement of a MeasurementSet on meshes of one topology. Made once per
// topology: it precomputes the edge graph and the per-part face lists, then measures, linearises
// and differentiates any vertex positions cheaply. All const methods are thread-safe.

#include "core/measure/Linearisation.h"
#include "core/measure/MeasurementDefinition.h"
#include "core/mesh/TriangleMesh.h"

#include <memory>
#include <utility>
#include <vector>

namespace mensura {

// VertexGradient (sparse d value / d V[vertex]) is defined in Linearisation.h.

class Measurer {
public:
  // faces: in, the shared topology; set: in, definitions with indices valid for `faces`.
  // Throws std::invalid_argument if an index is out of range.
  Measurer(Faces faces, MeasurementSet set);
  ~Measurer();
  Measurer(Measurer&&) noexcept;
  Measurer& operator=(Measurer&&) noexcept;

  int count() const;
  const MeasurementSet& set() const;
  const Faces& faces() const;

  // One measurement on `vertices` (in mm, rows matching the topology).
  double measure(int index, const Vertices& vertices) const;
  Eigen::VectorXd measureAll(const Vertices& vertices) const;

  // The measurement as segments (paper §4); `value` equals measure(index, vertices).
  Linearisation linearise(int index, const Vertices& vertices) const;

  // Exact derivative of measure(index, .) at `vertices` for the current combinatorics (path,
  // sliced edges, hull vertices, lowest vertex), including how slice points slide along their
  // edges when vertices move, the plane following its vertex and, for a normal along two
  // landmarks, turning with them. Agrees with finite differences where those are unchanged.
  // Sorted by vertex, one entry per vertex.
  VertexGradient gradient(int index, const Vertices& vertices) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace mensura
