#pragma once
// Why a measurement's value on a shape is not the quantity it names. Only circumferences can
// go wrong this way: their value is the hull of one chain of a plane slice, and when the plane
// leaves the body part, cuts two limbs, or misses the measurement's point, the number is still
// a perimeter (a 39 mm "hip") but of the wrong thing. A stage whose shape has a defect is not
// kept, and the defect is reported.

namespace mensura {

enum class MeasurementDefect {
  None,
  NoSlice,     // the plane does not cut the part
  OpenChain,   // the chain through the point ends on the part's boundary: the plane leaves it
  SeveralLoops, // the part is cut in more than one piece (e.g. both thighs below the crotch)
  MissesPoint  // no chain passes through the measurement's point: it left its part
};

// A short phrase for reports: "the plane leaves the body part".
const char* describe(MeasurementDefect defect);

} // namespace mensura
