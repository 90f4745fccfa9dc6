#pragma once
// STL: read ASCII or binary (told apart by the file size and the `solid ... facet` text), written
// binary (the form CAD and slicers expect; float coordinates).
// STL stores each triangle's three corners separately; corners with exactly equal coordinates
// are welded into one shared vertex (numbered in order of first appearance), so the result has
// real connectivity. Facet normals are ignored: the corner order gives the orientation.

#include "core/io/MeshContents.h"

#include <string>
#include <string_view>

namespace mensura {

// bytes:   in, the whole file
// source:  in, the name used in error messages (normally the path)
// options: in, limits and the manifold requirement
// Throws InputError naming source, the line (ASCII) or triangle index (binary) and the reason.
MeshContents readStl(std::string_view bytes, const std::string& source,
                     const MeshReadOptions& options = {});

// A binary STL: the 80-byte header holds "Mensura <version> binary STL" and the unit and up
// axis of `options` (STL has no field for them); then each triangle with its unit facet normal
// and float corners. The header never starts with "solid", which would make some readers take
// the file for ASCII.
// mesh:    in, must be valid (writeMesh checks it); coordinates are rounded to float
// options: in, unit and up only (STL has no vertex normals or colours)
std::string encodeStl(const TriangleMesh& mesh, const MeshWriteOptions& options = {});

} // namespace mensura
