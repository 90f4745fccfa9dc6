#pragma once
// MakeHuman's base mesh "hm08" (base.obj): the `body` group as a triangle mesh in mm, and the
// centres of the `joint-*` marker cubes, which MakeHuman places at the skeleton's joints and
// which the body parts are cut at. Helper geometry (eyes, teeth, clothes helpers) is dropped.

#include "core/mesh/TriangleMesh.h"

#include <filesystem>
#include <map>
#include <string>

namespace mensura::makehuman {

// Units of base.obj and of the targets: decimetres (MakeHuman reports height as 10 x units cm).
inline constexpr double millimetresPerUnit = 100.0;

struct BaseMesh {
  TriangleMesh body;                             // mm; vertex i is base.obj vertex i
  std::map<std::string, Eigen::Vector3d> joints; // "r-knee" -> centre in mm ("joint-" dropped)
};

// Reads base.obj, keeps the `body` group (quads fan-triangulated) and the joint centres.
// Throws InputError naming the file if it cannot be read, has no `body` group, or if the body's
// vertices are not the file's first vertices (the targets index the file's vertex list).
BaseMesh readBaseMesh(const std::filesystem::path& objPath);

} // namespace mensura::makehuman
