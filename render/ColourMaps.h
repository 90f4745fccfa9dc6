#pragma once
// Colours of the body scene. Signed quantities (distance to a reference, stage-2 displacement)
// use one symmetric diverging map centred on zero (cool-warm, Moreland 2009), so that blue means
// "inside / shrunk", red "outside / grown" and white "unchanged" whatever the range. Measurement
// errors go from green (met) through yellow to red.

#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <array>

class vtkLookupTable;

namespace mensura::render {

using Rgb = std::array<unsigned char, 3>;

// The lookup table of the diverging map over [-range, range]; NaN maps to grey.
// range: in, > 0 (a non-positive or non-finite range is replaced by 1).
vtkSmartPointer<vtkLookupTable> divergingLookupTable(double range);

// Colour of `value` in divergingLookupTable(range) (values beyond the range are clamped).
Rgb divergingColour(double value, double range);

// The symmetric range that shows `values` well: the 99th percentile of |value| over the finite
// entries (so that one outlier does not wash out the map), at least `floor`.
double symmetricRange(const Eigen::VectorXd& values, double floor = 1e-3);

// The smallest of 1, 2, 2.5, 5 times a power of ten that is >= value (> 0), so that a scalar
// bar's five labels read as round numbers.
double niceNumberAbove(double value);

// The NaN guard run before anything is rendered: replaces every non-finite entry with NaN (so
// it shows grey instead of poisoning ranges) and returns how many there were.
int markNonFinite(Eigen::VectorXd& values);

// Error colour scale, in mm of |achieved - target|: at or below metMm green, at badMm and
// beyond red, yellow half way.
struct ErrorScale {
  double metMm = 1.0;
  double badMm = 10.0;
};
Rgb errorColour(double absoluteErrorMm, const ErrorScale& scale = {});

// Colour for a measurement that has no target (neither met nor missed).
inline constexpr Rgb neutralOverlayColour{70, 130, 220};

} // namespace mensura::render
