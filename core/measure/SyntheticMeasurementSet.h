#pragma once
// A body-like measurement set for any upright mesh, for benchmarks and tests that have no body
// template: the mix of a real body set (3 heights, 14 Euclidean lengths, 4 geodesics,
// 7 circumferences of which 4 on body-part-like bands, one with a landmark axis and one tilted,
// and 2 composites of 4 geodesics), 30 in all, with landmarks chosen by position on the mesh.

#include "core/measure/MeasurementDefinition.h"
#include "core/mesh/TriangleMesh.h"

namespace mensura {

// mesh: in, any mesh with faces, standing along `up`; up: in, unit.
// Landmarks are named "l<height %>_<azimuth degrees>": the surface vertex at that fraction of the
// mesh's height that lies furthest out in that direction about its vertical axis.
MeasurementSet syntheticMeasurementSet(const TriangleMesh& mesh,
                                       const Eigen::Vector3d& up = Eigen::Vector3d::UnitY());

} // namespace mensura
