#pragma once
// STL, read only, ASCII or binary (told apart by the file size and the `solid ... facet` text).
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

} // namespace mensura
