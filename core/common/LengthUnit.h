#pragma once
// The length units of Mensura's files, options and displays. Bodies and measurements are
// always held in millimetres; a unit only converts what is read, written or shown.

#include <array>
#include <optional>
#include <string>

namespace mensura {

enum class LengthUnit { Millimetre, Centimetre, Metre, Inch };

inline constexpr std::array<LengthUnit, 4> lengthUnits{
    LengthUnit::Millimetre, LengthUnit::Centimetre, LengthUnit::Metre, LengthUnit::Inch};
// The units a tape is read in, which the designer shows and takes: body measurements in
// metres ("0.9820 m") are no one's habit.
inline constexpr std::array<LengthUnit, 3> tapeUnits{LengthUnit::Millimetre,
                                                     LengthUnit::Centimetre, LengthUnit::Inch};

double millimetresPer(LengthUnit unit); // 1, 10, 1000, 25.4
inline double fromMillimetres(double mm, LengthUnit unit) { return mm / millimetresPer(unit); }
inline double toMillimetres(double value, LengthUnit unit) { return value * millimetresPer(unit); }

const char* symbol(LengthUnit unit);   // "mm", "cm", "m", "in"
const char* unitName(LengthUnit unit); // "millimetres", "centimetres", "metres", "inches"
// The symbols and the names, British or American, singular or plural ("inch", "meters");
// nullopt for anything else.
std::optional<LengthUnit> lengthUnitFromString(const std::string& text);
// The same, for the tape units only.
std::optional<LengthUnit> tapeUnitFromString(const std::string& text);

// Decimals worth showing in that unit: 0.1 mm, or a little coarser.
int displayDecimals(LengthUnit unit);

} // namespace mensura
