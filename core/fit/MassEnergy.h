#pragma once
// The body-mass term of the energies. A mass m = rho V(X) enters as the length it stands for,
// the side c = V^(1/3) of the cube of its volume (lengthEquivalent in MeasurementDefinition.h),
// so that it weighs as a length does under either EnergyWeighting:
//   Paper:          r = c^2 - c_t^2              (one segment of length c, target c_t)
//   PerMeasurement: r = (c^2 - c_t^2) / (2 c_t)  (about c - c_t, in mm)
// Unlike a segment it is not frozen at a linearisation: V is an exact cubic of the positions,
// evaluated on the whole mesh (core/measure/EnclosedVolume.h), so its gradient is dense.

#include "core/fit/MeasurementEnergy.h"
#include "core/measure/MeasurementDefinition.h"
#include "core/mesh/TriangleMesh.h"

namespace mensura {

class MassEnergy {
public:
  // faces: in, the closed topology, kept by reference (must outlive this object);
  // mass: in, its density; targetKg: in, > 0; stiffness: in, > 0, a further factor on r.
  MassEnergy(const Faces& faces, const MassDefinition& mass, double targetKg,
             EnergyWeighting weighting, double stiffness = 1.0);

  // r at `mesh` (all vertices) and, when `gradient` is not null, dr/dX (resized to mesh).
  double residual(const Vertices& mesh, Vertices* gradient = nullptr) const;
  // r for an enclosed volume (mm^3) and, when `derivative` is not null, dr/dV: for stage 1,
  // which holds V linear in the PCA weights at each linearisation.
  double residualOfVolume(double volume, double* derivative = nullptr) const;
  // r^2, and d(r^2)/dX.
  double value(const Vertices& mesh) const;
  double value(const Vertices& mesh, Vertices& gradient) const;

  double massOf(const Vertices& mesh) const; // kg
  const Faces& faces() const { return faces_; }
  double targetKg() const { return targetKg_; }

  // As MeasurementEnergy::negligibleValue: r^2 when c is off c_t by relativeLengthError of c_t.
  double negligibleValue(double relativeLengthError) const;

private:
  const Faces& faces_;
  double kgPerMm3_;
  double targetKg_;
  double targetSide_; // c_t, mm
  double scale_;      // of the residual: 1, or 1 / (2 c_t)
};

} // namespace mensura
