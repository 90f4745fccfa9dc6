#include "core/common/LengthUnit.h"

#include <algorithm>
#include <utility>

namespace mensura {

double millimetresPer(LengthUnit unit) {
  switch (unit) {
  case LengthUnit::Millimetre: return 1.0;
  case LengthUnit::Centimetre: return 10.0;
  case LengthUnit::Metre: return 1000.0;
  case LengthUnit::Inch: return 25.4;
  }
  return 1.0;
}

const char* symbol(LengthUnit unit) {
  switch (unit) {
  case LengthUnit::Millimetre: return "mm";
  case LengthUnit::Centimetre: return "cm";
  case LengthUnit::Metre: return "m";
  case LengthUnit::Inch: return "in";
  }
  return "mm";
}

const char* unitName(LengthUnit unit) {
  switch (unit) {
  case LengthUnit::Millimetre: return "millimetres";
  case LengthUnit::Centimetre: return "centimetres";
  case LengthUnit::Metre: return "metres";
  case LengthUnit::Inch: return "inches";
  }
  return "millimetres";
}

std::optional<LengthUnit> lengthUnitFromString(const std::string& text) {
  using enum LengthUnit;
  static constexpr std::pair<const char*, LengthUnit> spellings[] = {
      {"mm", Millimetre}, {"millimetre", Millimetre}, {"millimetres", Millimetre},
      {"millimeter", Millimetre}, {"millimeters", Millimetre},
      {"cm", Centimetre}, {"centimetre", Centimetre}, {"centimetres", Centimetre},
      {"centimeter", Centimetre}, {"centimeters", Centimetre},
      {"m", Metre}, {"metre", Metre}, {"metres", Metre}, {"meter", Metre}, {"meters", Metre},
      {"in", Inch}, {"inch", Inch}, {"inches", Inch}};
  for (const auto& [spelling, unit] : spellings)
    if (text == spelling) return unit;
  return std::nullopt;
}

std::optional<LengthUnit> tapeUnitFromString(const std::string& text) {
  const auto unit = lengthUnitFromString(text);
  if (!unit || std::find(tapeUnits.begin(), tapeUnits.end(), *unit) == tapeUnits.end())
    return std::nullopt;
  return unit;
}

int displayDecimals(LengthUnit unit) {
  switch (unit) {
  case LengthUnit::Millimetre: return 1;
  case LengthUnit::Centimetre: return 2;
  case LengthUnit::Metre: return 4;
  case LengthUnit::Inch: return 2;
  }
  return 1;
}

} // namespace mensura
