#include "render/ColourMaps.h"

#include <vtkColorTransferFunction.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace mensura::render {

namespace {
double sanitisedRange(double range) {
  return std::isfinite(range) && range > 0 ? range : 1.0;
}

unsigned char toByte(double c) {
  return static_cast<unsigned char>(std::clamp(std::lround(c * 255.0), 0L, 255L));
}
} // namespace

vtkSmartPointer<vtkLookupTable> divergingLookupTable(double range) {
  range = sanitisedRange(range);
  // Moreland's cool-warm end points, interpolated in his diverging colour space.
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToDiverging();
  ctf->AddRGBPoint(-range, 0.230, 0.299, 0.754);
  ctf->AddRGBPoint(range, 0.706, 0.016, 0.150);

  constexpr int entries = 256;
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(entries);
  lut->SetRange(-range, range);
  for (int i = 0; i < entries; ++i) {
    const double x = -range + 2.0 * range * i / (entries - 1);
    double rgb[3];
    ctf->GetColor(x, rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->SetNanColor(0.55, 0.55, 0.55, 1.0);
  return lut;
}

Rgb divergingColour(double value, double range) {
  range = sanitisedRange(range);
  // Shares the table with divergingLookupTable so exported colours equal rendered ones.
  static const vtkSmartPointer<vtkLookupTable> unit = divergingLookupTable(1.0);
  double rgb[4]; // GetNanColor writes RGBA
  if (!std::isfinite(value)) {
    unit->GetNanColor(rgb);
  } else {
    unit->GetColor(std::clamp(value / range, -1.0, 1.0), rgb);
  }
  return {toByte(rgb[0]), toByte(rgb[1]), toByte(rgb[2])};
}

double symmetricRange(const Eigen::VectorXd& values, double floor) {
  std::vector<double> magnitudes;
  magnitudes.reserve(static_cast<std::size_t>(values.size()));
  for (const double v : values)
    if (std::isfinite(v)) magnitudes.push_back(std::abs(v));
  if (magnitudes.empty()) return floor;
  const auto k = static_cast<std::size_t>(std::floor(0.99 * double(magnitudes.size() - 1)));
  std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<long>(k), magnitudes.end());
  return std::max(magnitudes[k], floor);
}

double niceNumberAbove(double value) {
  if (!std::isfinite(value) || value <= 0) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(value)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * power >= value * (1 - 1e-12)) return m * power;
  return 10.0 * power;
}

int markNonFinite(Eigen::VectorXd& values) {
  int count = 0;
  for (double& v : values) {
    if (!std::isfinite(v)) {
      v = std::numeric_limits<double>::quiet_NaN();
      ++count;
    }
  }
  return count;
}

Rgb errorColour(double absoluteErrorMm, const ErrorScale& scale) {
  const double e = std::abs(absoluteErrorMm);
  if (!std::isfinite(e)) return {200, 30, 30};
  const double span = std::max(scale.badMm - scale.metMm, 1e-9);
  const double t = std::clamp((e - scale.metMm) / span, 0.0, 1.0);
  // green (40,170,60) -> yellow (235,200,40) -> red (215,40,40)
  const auto mix = [](double a, double b, double u) { return a + (b - a) * u; };
  double r, g, b;
  if (t < 0.5) {
    const double u = t / 0.5;
    r = mix(40, 235, u), g = mix(170, 200, u), b = mix(60, 40, u);
  } else {
    const double u = (t - 0.5) / 0.5;
    r = mix(235, 215, u), g = mix(200, 40, u), b = mix(40, 40, u);
  }
  return {static_cast<unsigned char>(std::lround(r)), static_cast<unsigned char>(std::lround(g)),
          static_cast<unsigned char>(std::lround(b))};
}

} // namespace mensura::render
