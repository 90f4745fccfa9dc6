#pragma once
// The template of the built-in population: the SDF body meshed once at a triangle budget, plus
// everything the subjects are made from and measured with:
//   - per vertex, the weights of the segments whose maps move it (smooth across the blends);
//   - per morph feature, a displacement of every vertex (the SDF with that feature added,
//     reached along the vertex normals);
//   - the body parts (a face set per segment), the named landmarks, and the body measurement
//     catalogue defined on them, plus the internal measurements the generator fits.

#include "core/common/Cancellation.h"
#include "core/measure/MeasurementDefinition.h"
#include "core/mesh/TriangleMesh.h"
#include "core/population/synthetic/BodyShape.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace mensura::synth {

enum class Morph : int { Bust, Belly, Buttocks, Muscle };
inline constexpr int morphCount = 4;

// Up to four segments move a vertex; weights sum to 1.
struct VertexWeights {
  std::array<std::int8_t, 4> segment{-1, -1, -1, -1};
  std::array<float, 4> weight{};
};

struct BodyTemplate {
  BodyShape shape; // the template SDF and the segments' core sections
  TriangleMesh mesh;
  std::vector<VertexWeights> weights;
  std::array<Vertices, morphCount> morphs;
  std::vector<int> faceSegment;      // per face, its Segment
  MeasurementSet measurementSet;     // the catalogue (bodyMeasurementCatalogue) on this mesh
  MeasurementSet fitSet;             // the catalogue plus the internal measurements fitted

  int landmark(const std::string& name) const; // vertex index; throws if unknown
  Vec3 landmarkPosition(const std::string& name) const;
};

// Builds the template with about `faceBudget` triangles (exactly that many, rounded up to
// even). Deterministic. Throws std::runtime_error if the mesh comes out non-manifold or not
// of genus 0 (a defect of the design, never of input), Cancelled if cancelled.
BodyTemplate buildBodyTemplate(int faceBudget, const CancellationToken& cancel = {});

} // namespace mensura::synth
