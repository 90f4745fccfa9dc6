#pragma once
// A stage's step, taken back where it folded the surface into itself. Where a small model's
// stage 1 shortens a neck, the back of the skull cuts into the nape (ANSUR women rows 38, 70,
// 147 on the spot check's model); keeping part of the step instead left stature 20-30 mm for
// stage 2, which pulled fins to meet it. Here the step's displacement is replaced, on the
// vertices within a few rings of the intersecting triangles, by the smoothest one (least
// sum |L d|^2, L the uniform Laplacian) that agrees with the step on two rings around them:
// the compression that folded the surface spreads out, and the rest of the step stays.

#include "core/mesh/MeshTopology.h"
#include "core/mesh/TriangleMesh.h"

namespace mensura {

// before: in, a shape without self-intersections; after: in/out, before + the step;
// faces, topology: in, of both. Widens the region (4, 8, 16 rings) until no triangles
// intersect. Returns false, with `after` as it came, if they still do at 16 rings.
bool repairFolds(const Vertices& before, Vertices& after, const Faces& faces,
                 const MeshTopology& topology);

} // namespace mensura
