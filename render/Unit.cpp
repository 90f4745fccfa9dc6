#include "render/Unit.h"

namespace mensura::render {

double perMillimetre(LengthUnit unit) {
  switch (unit) {
  case LengthUnit::Millimetre:
    return 1.0;
  case LengthUnit::Centimetre:
    return 0.1;
  case LengthUnit::Inch:
    return 1.0 / 25.4;
  }
  return 1.0;
}

const char* symbol(LengthUnit unit) {
  switch (unit) {
  case LengthUnit::Millimetre:
    return "mm";
  case LengthUnit::Centimetre:
    return "cm";
  case LengthUnit::Inch:
    return "in";
  }
  return "mm";
}

std::optional<LengthUnit> lengthUnitFromString(const std::string& text) {
  if (text == "mm" || text == "millimetre" || text == "millimeter") return LengthUnit::Millimetre;
  if (text == "cm" || text == "centimetre" || text == "centimeter") return LengthUnit::Centimetre;
  if (text == "in" || text == "inch" || text == "inches") return LengthUnit::Inch;
  return std::nullopt;
}

int displayDecimals(LengthUnit unit) {
  switch (unit) {
  case LengthUnit::Millimetre:
    return 1;
  case LengthUnit::Centimetre:
    return 2;
  case LengthUnit::Inch:
    return 2;
  }
  return 1;
}

} // namespace mensura::render
