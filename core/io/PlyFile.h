#pragma once
// PLY (Stanford polygon format): ASCII, binary little- and big-endian.
// Reads a `vertex` element with x, y, z of any numeric type and optional red, green, blue (other
// properties skipped) and a `face` element with a `vertex_indices` (or `vertex_index`) list;
// every other element is skipped. Writes double (or float) coordinates, optional nx, ny, nz
// normals of the same type, optional uchar colours, `comment` lines and
// `list uchar int vertex_indices`.

#include "core/io/MeshContents.h"

#include <ostream>
#include <string>
#include <string_view>

namespace mensura {

// bytes:   in, the whole file
// source:  in, the name used in error messages (normally the path)
// options: in, limits and the manifold requirement
// Throws InputError naming source, the line (ASCII) or element index (binary) and the reason.
MeshContents readPly(std::string_view bytes, const std::string& source,
                     const MeshReadOptions& options = {});

// out:     out, receives the file (open it in binary mode)
// mesh:    in, must be valid (writeMesh checks it)
// options: in, binary or ASCII, endianness, precision and optional colours
void writePly(std::ostream& out, const TriangleMesh& mesh, const MeshWriteOptions& options = {});

// The same file as bytes in memory.
std::string encodePly(const TriangleMesh& mesh, const MeshWriteOptions& options = {});

} // namespace mensura
