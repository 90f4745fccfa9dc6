#pragma once
// Body parts of the hm08 body as triangle sets: head, neck, torso and, per side, upper arm,
// forearm, hand, thigh, lower leg and foot (these 15 partition the surface), plus the unions
// arm_<side> and leg_<side>. Our own work: each limb segment is the connected region of
// triangles beyond a cutting plane at a MakeHuman joint marker, perpendicular to the bone (the
// bisector of both bones at the elbow and knee); the shoulder is cut along the armscye
// (axilla to acromion), the thigh at the crotch, the neck between the planes cervicale-
// suprasternale and inion-throat. Whatever no limb, neck or head claims is the torso.

#include "core/measure/MeasurementDefinition.h"
#include "core/population/makehuman/BaseMesh.h"

#include <map>
#include <string>
#include <vector>

namespace mensura::makehuman {

// base:      in, the base body and its joint centres
// landmarks: in, hm08Landmarks()
// Throws InputError (source "base.obj") if a joint marker it cuts at is missing.
std::vector<BodyPart> hm08Parts(const BaseMesh& base, const std::map<std::string, int>& landmarks);

} // namespace mensura::makehuman
