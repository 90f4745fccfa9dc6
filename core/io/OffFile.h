#pragma once
// Geomview OFF, read only: `OFF`, `COFF` (vertex colours), `NOFF` and `CNOFF` (normals skipped),
// counts on the keyword line or the next, `#` comments. Polygons are fan-triangulated; face
// colours are ignored. Binary OFF and 4D/n-D variants are refused with a clear message.

#include "core/io/MeshContents.h"

#include <string>
#include <string_view>

namespace mensura {

// text:    in, the whole file
// source:  in, the name used in error messages (normally the path)
// options: in, limits and the manifold requirement
// Throws InputError naming source, the line and the reason.
MeshContents readOff(std::string_view text, const std::string& source,
                     const MeshReadOptions& options = {});

} // namespace mensura
