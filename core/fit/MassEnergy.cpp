#include "core/fit/MassEnergy.h"

#include "core/measure/EnclosedVolume.h"

#include <cmath>
#include <stdexcept>

namespace mensura {

MassEnergy::MassEnergy(const Faces& faces, const MassDefinition& mass, double targetKg,
                       EnergyWeighting weighting, double stiffness)
    : faces_(faces), kgPerMm3_(mass.kilogramsPerCubicMillimetre()), targetKg_(targetKg) {
  if (!(targetKg > 0.0) || !(kgPerMm3_ > 0.0) || !(stiffness > 0.0))
    throw std::invalid_argument(
        "MassEnergy: the target mass, the density and the stiffness must be positive");
  targetSide_ = std::cbrt(targetKg / kgPerMm3_);
  scale_ = stiffness *
           (weighting == EnergyWeighting::PerMeasurement ? 1.0 / (2.0 * targetSide_) : 1.0);
}

double MassEnergy::massOf(const Vertices& mesh) const {
  return kgPerMm3_ * enclosedVolume(faces_, mesh);
}

double MassEnergy::residualOfVolume(double volume, double* derivative) const {
  // c^2 = V^(2/3); a body turned inside out (V <= 0) is as far as a body of no volume.
  const double side = std::cbrt(std::max(volume, 0.0));
  // d(c^2)/dV = (2/3) V^(-1/3); at V = 0 it is unbounded, so no step is taken.
  if (derivative) *derivative = side > 0.0 ? scale_ * 2.0 / (3.0 * side) : 0.0;
  return scale_ * (side * side - targetSide_ * targetSide_);
}

double MassEnergy::residual(const Vertices& mesh, Vertices* gradient) const {
  if (!gradient) return residualOfVolume(enclosedVolume(faces_, mesh));
  double dr = 0.0;
  const double r = residualOfVolume(enclosedVolumeGradient(faces_, mesh, *gradient), &dr);
  *gradient *= dr;
  return r;
}

double MassEnergy::value(const Vertices& mesh) const {
  const double r = residual(mesh);
  return r * r;
}

double MassEnergy::value(const Vertices& mesh, Vertices& gradient) const {
  const double r = residual(mesh, &gradient);
  gradient *= 2.0 * r;
  return r * r;
}

double MassEnergy::negligibleValue(double relativeLengthError) const {
  const double r = 2.0 * relativeLengthError * targetSide_ * targetSide_ * scale_;
  return r * r;
}

} // namespace mensura
