#pragma once
// Directions of the training measurements along which the bodies spread by less than this share
// of the leading direction's spread (standard deviations, in standardised units) carry nothing a
// model can learn: left against right of a symmetric population, or an identity of the template
// that the bodies follow to mesh noise. Real input is off them by tenths of a millimetre, and
// inverting them would turn that into tens of standard deviations. Feature analysis and the
// inference of unset measurements both leave them out.

namespace mensura {

inline constexpr double kNegligibleSpread = 2e-3;

} // namespace mensura
