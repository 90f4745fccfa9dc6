#pragma once
// The measurement energy E_m = E_e + E_g + E_c of paper §4, built from the measurements'
// linearisations (core/measure/Linearisation.h) frozen at one shape:
//
//   E_m = sum over segments e of ( |q_e - p_e|^2 - l_t(e)^2 )^2,   l_t(e) = l_t * l_g(e) / l_g
//
// with l_t the measurement's target, l_g(e) the segment's length and l_g the measurement's
// value at linearisation time (for a Euclidean distance l_t(e) = l_t). Heights measure along
// their axis: |axis . (q_e - p_e)|^2 replaces the squared length, and heights to the floor add
// one-sided guard terms that keep the floor where the segment starts. Units: mm, so E_m is
// in mm^4.
//
// The energy only sees the vertices its segments touch. It works on those alone, in a compact
// numbering (vertices()[i] is mesh vertex number of compact vertex i), so that stage 1 needs
// only their rows of the PCA basis and stage 2 only their positions.

#include "core/measure/Linearisation.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace mensura {

// How the segments' residuals are weighed.
enum class EnergyWeighting {
  // The paper's: each segment's (|d|^2 - l_t(e)^2)^2 as it is, so a measurement counts by the
  // square of its segments' lengths (stature's one 1.7 m segment outweighs a girth's hundred
  // 1 cm hull edges by 10^8).
  Paper,
  // Each residual scaled by l_g / (2 l_t(e) sqrt(sum over segments of l_g(e)^2)): a measurement
  // whose segments are all off by the same share then costs its own error squared, in mm^2,
  // whatever its kind and segment count.
  PerMeasurement
};

class MeasurementEnergy {
public:
  // One segment: d = sum_k weight[k] * P[vertex[k]] (compact indices), d = q_e - p_e.
  struct Term {
    std::array<int, 4> vertex{};
    std::array<double, 4> weight{};
    double targetSquared = 0.0; // l_t(e)^2
    bool alongAxis = false;     // heights: (axis . d)^2 instead of |d|^2
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    // A floor guard (Linearisation::floorGuard): d runs from the floor vertex to a vertex near
    // it, and the residual is guardScale * min(0, axis . d), zero while that vertex stays
    // above the floor; guardScale = 2 l_t makes a vertex sinking by h below the floor cost as
    // much as the height being off by h.
    bool guard = false;
    double guardScale = 0.0;
    int measurement = 0; // position in the `linearisations` given to the constructor
    double scale = 1.0;  // of the residual (EnergyWeighting)
  };

  MeasurementEnergy() = default;
  // linearisations: in, of the measurements to fit, taken at `at`
  // targets:        in, one target value (mm) per linearisation
  // at:             in, the mesh the linearisations were taken on
  // A measurement with no segments or zero length contributes nothing.
  MeasurementEnergy(const std::vector<Linearisation>& linearisations,
                    const std::vector<double>& targets, const Vertices& at,
                    EnergyWeighting weighting = EnergyWeighting::Paper);

  const std::vector<int>& vertices() const { return vertices_; } // ascending mesh indices
  const std::vector<Term>& terms() const { return terms_; }
  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  bool empty() const { return terms_.empty(); }

  // The rows of `mesh` at vertices(), in compact order.
  Vertices gather(const Vertices& mesh) const;
  // mesh.row(vertices()[i]) += compact.row(i).
  void scatterAdd(const Vertices& compact, Vertices& mesh) const;

  // positions: in, compact (vertexCount() x 3). gradient: out, compact, dE_m/dP.
  double value(const Vertices& positions) const;
  double value(const Vertices& positions, Vertices& gradient) const;

  // Each measurement's length at compact positions, summed over its segments (not its guards):
  // what it measures while its combinatorics stay those of the linearisation. One entry per
  // linearisation given to the constructor.
  Eigen::VectorXd lengths(const Vertices& positions) const;
  // TerminationCriteria's length test between two iterates, from their lengths() and the
  // energies being minimised there: true when no length moved by more than tolerance + share *
  // (the largest |length - target| at `after`) and the energy fell by at most share of itself
  // (a short step of a line search moves the lengths little but is not the tail).
  bool lengthsSettled(const Eigen::VectorXd& before, const Eigen::VectorXd& after,
                      double energyBefore, double energyAfter, double tolerance,
                      double share) const;

  // The energy at which every segment is off its target length by the relative error
  // `relativeLengthError` (r_e = 2 eps l_t(e)^2 scale): sum of (2 eps l_t(e)^2 scale)^2. Below it the
  // targets are met to that precision and E_m is rounding noise, not information.
  double negligibleValue(double relativeLengthError) const;

  // Per term, for Gauss-Newton: the residual r_e = scale (|d_e|^2 - l_t(e)^2) (or along the
  // axis) and its gradient with respect to d_e, so that dr_e/dP[vertex[k]] = weight[k] * dr/dd.
  struct Residual {
    double value = 0.0;
    Eigen::Vector3d dd = Eigen::Vector3d::Zero();
  };
  void residuals(const Vertices& positions, std::vector<Residual>& out) const;

  // The difference vector d_e of a term at compact positions.
  Eigen::Vector3d difference(const Term& term, const Vertices& positions) const {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k)
      d += term.weight[std::size_t(k)] * positions.row(term.vertex[std::size_t(k)]).transpose();
    return d;
  }

private:
  std::vector<int> vertices_;
  std::vector<Term> terms_;
  Eigen::VectorXd targets_; // per linearisation
};

} // namespace mensura
