#pragma once
// Wavefront OBJ: `v x y z [r g b]`, `f` with v, v/vt, v//vn and v/vt/vn corners and negative
// (relative) indices; polygons are fan-triangulated. Face groups (`g`) are kept per triangle,
// so an importer can select e.g. MakeHuman's `body`. vt, vn, o, s, usemtl, mtllib and the other
// standard statements are accepted and ignored; an unknown statement is an error.

#include "core/io/MeshContents.h"

#include <ostream>
#include <string>
#include <string_view>

namespace mensura {

// text:    in, the whole file
// source:  in, the name used in error messages (normally the path)
// options: in, limits and the manifold requirement
// Throws InputError naming source, the line and the reason.
MeshContents readObj(std::string_view text, const std::string& source,
                     const MeshReadOptions& options = {});

// out:     out, receives the file
// mesh:    in, must be valid (writeMesh checks it)
// options: in, optional colours (`v x y z r g b`, channels in 0..1), normals (`vn`, and faces
//          `f a//a b//b c//c`) and comment lines; the PLY settings are ignored
void writeObj(std::ostream& out, const TriangleMesh& mesh, const MeshWriteOptions& options = {});

// The same file as text in memory.
std::string encodeObj(const TriangleMesh& mesh, const MeshWriteOptions& options = {});

} // namespace mensura
