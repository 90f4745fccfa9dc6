#pragma once
// Every measurement of bodyMeasurementCatalogue() defined on the hm08 body, in the ANSUR II
// sense: heights vertical from the floor; lengths between landmarks; torso girths horizontal on
// the torso; limb girths perpendicular to the limb axis given by two landmarks, on that limb
// only; knee and arm circumferences as four geodesics through four landmarks around the limb.

#include "core/measure/MeasurementDefinition.h"
#include "core/population/makehuman/BaseMesh.h"

namespace mensura::makehuman {

// The MakeHuman bodies' density (kg/m^3) for their body_mass (docs/populations.md).
inline constexpr double hm08BodyDensity = 1000.0;

// base: in, the base body (mm) and its joint centres, from readBaseMesh.
// Returns landmarks (hm08Landmarks), parts (hm08Parts) and the measurements, with up = +y and
// front = +z. Throws InputError if base.obj lacks a joint marker the parts are cut at.
MeasurementSet hm08MeasurementSet(const BaseMesh& base);

} // namespace mensura::makehuman
