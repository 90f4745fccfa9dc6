#pragma once
// The anatomy on the template mesh: which faces form which body part, where the named
// landmarks are (ISO 7250 / ANSUR II points: vertex, cervicale, acromion, radiale, stylion,
// trochanterion, lateral femoral epicondyle, malleolus, pternion, acropodion, crotch,
// omphalion, chest point, buttock point, gluteal furrow, ...), and the measurements defined on
// them. Used by buildBodyTemplate only.

#include "core/population/synthetic/BodyTemplate.h"

namespace mensura::synth {

// The built-in bodies' density (kg/m^3) for their body_mass: the least-squares ratio of
// ANSUR II weights to the volumes of the bodies predicted from the rest of those people's
// measurements (docs/populations.md gives the figures and the command).
inline constexpr double builtInBodyDensity = 1078.0;

// Fills t.faceSegment and the parts of both measurement sets. dominant: in, per vertex the
// segment nearest to it.
void defineParts(BodyTemplate& t, const std::vector<int>& dominant);

// Fills the landmarks of both measurement sets, and moves the landmark vertices (by less than
// an edge) so that they are exactly symmetric. Needs the parts.
void defineLandmarks(BodyTemplate& t);

// Fills t.measurementSet with the body measurement catalogue and t.fitSet with it plus the
// internal measurements the generator fits (heights of stations, lengths and girths ANSUR II
// measures but the catalogue does not). Needs the parts and landmarks.
void defineMeasurements(BodyTemplate& t);

} // namespace mensura::synth
