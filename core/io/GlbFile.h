#pragma once
// glTF 2.0 binary (.glb), written through tinygltf (Debian's libtinygltf-dev), for Blender, game
// engines and web viewers. One mesh, one node, one scene: POSITION (float, with the min and max
// the specification requires), NORMAL, optional COLOR_0 (float RGB, linear as glTF wants, from
// the 8-bit sRGB colours) and unsigned-int triangle indices, all in the one BIN chunk. The
// unit and the up axis go into the asset's extras; glTF itself fixes them as metres and +Y,
// which the caller must already have converted to (core/io/MeshExport.h does).
// Write only: Mensura reads no glTF.

#include "core/io/MeshContents.h"

#include <string>

namespace mensura {

// mesh:    in, must be valid (writeMesh checks it); coordinates are rounded to float
// options: in, normals (written when given), colours, unit and up (asset extras)
std::string encodeGlb(const TriangleMesh& mesh, const MeshWriteOptions& options = {});

} // namespace mensura
