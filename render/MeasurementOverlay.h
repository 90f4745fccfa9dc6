#pragma once
// Measurements drawn on the body: the segments of each measurement's Linearisation (Euclidean
// chords, geodesic paths along edges, the convex hull of a circumference's slice) lifted a
// little off the surface so they are not hidden in it, each coloured by its error. Heights are
// drawn as vertical rods in front of the body and beside its right side, from the landmark's
// level down to the other end's level, with a tick to the landmark, like a measuring rod.

#include "core/measure/Linearisation.h"
#include "core/mesh/TriangleMesh.h"
#include "render/ColourMaps.h"

#include <vtkSmartPointer.h>

#include <optional>
#include <vector>

class vtkPolyData;

namespace mensura::render {

struct MeasurementOverlay {
  int measurement = -1;          // index in the measurement set (what a pick returns)
  Linearisation linearisation;   // at (or near) the shape being drawn
  std::optional<double> errorMm; // achieved - target; nullopt: no target, drawn neutral
};

// One drawn straight piece, in world coordinates.
struct OverlayPiece {
  Eigen::Vector3d from, to;
  int measurement = -1;
  Rgb colour{};
};

// The pieces of `overlays` drawn on `vertices`.
// normals:   in, vertexNormals(vertices, faces), used to lift points off the surface by `lift`;
// up, front: in, the body's axes (heights stand in front of the body, beside its right side).
std::vector<OverlayPiece> overlayPieces(const std::vector<MeasurementOverlay>& overlays,
                                        const Vertices& vertices, const Vertices& normals,
                                        const Eigen::Vector3d& up, const Eigen::Vector3d& front,
                                        double lift, const ErrorScale& scale = {});

// Lines with a cell colour array "colour" (RGB bytes) and cell ids "measurement".
// only: in, -1 for every piece, else the pieces of that measurement only.
vtkSmartPointer<vtkPolyData> overlayPolyData(const std::vector<OverlayPiece>& pieces,
                                             int only = -1);

} // namespace mensura::render
