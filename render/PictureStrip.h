#pragma once
// A grid of bodies of one topology for side-by-side comparison (the paper's Fig. 8: one row per
// method, one column per subject), every tile drawn from the same direction and at the same
// scale (one frame box for all), each with a small caption. Needs an X display.

#include "core/mesh/TriangleMesh.h"
#include "render/CameraViews.h"
#include "render/Snapshot.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace mensura::render {

struct StripRow {
  std::string label;                 // shown on every tile of the row ("ground truth", "full")
  std::vector<Vertices> bodies;      // one per column
  std::vector<std::string> captions; // optional, one per column (the subject id); may be empty
};

// rows: in, all with the same number of bodies, each of faces' topology and finite;
// up, front: in, the bodies' axes; tile: in, pixels of one tile.
// Throws std::invalid_argument for ragged rows or bad meshes, std::runtime_error without a display.
Image renderPictureStrip(const std::vector<StripRow>& rows, const Faces& faces,
                         const Eigen::Vector3d& up, const Eigen::Vector3d& front, int tileWidth,
                         int tileHeight, View view = View::Front);

} // namespace mensura::render
