#pragma once
// The designer's design file ({"format": "mensura-design", "version": 1, "model", "unit",
// "parameters", "targets": {name: mm}}): its identity, here below the designer because the
// CLI's measurements reader (core/io/MeasurementTargetsFile) takes a design's targets too.

namespace mensura {

inline constexpr const char* designFormatId = "mensura-design";
inline constexpr int designFormatVersion = 1;

} // namespace mensura
