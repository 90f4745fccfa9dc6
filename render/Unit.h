#pragma once
// Length units the designer shows (values are always stored in mm; these only convert for
// display and input).

#include <optional>
#include <string>

namespace mensura::render {

enum class LengthUnit { Millimetre, Centimetre, Inch };

// How many `unit` make one millimetre (mm -> unit is a multiplication by this).
double perMillimetre(LengthUnit unit);
inline double fromMillimetres(double mm, LengthUnit unit) {
  return mm * perMillimetre(unit);
}
inline double toMillimetres(double value, LengthUnit unit) {
  return value / perMillimetre(unit);
}

const char* symbol(LengthUnit unit); // "mm", "cm", "in"
// Accepts the symbols and the long names ("millimetre", "inch", ...); nullopt otherwise.
std::optional<LengthUnit> lengthUnitFromString(const std::string& text);

// Decimals worth showing in that unit (0.1 mm resolution or a little coarser).
int displayDecimals(LengthUnit unit);

} // namespace mensura::render
