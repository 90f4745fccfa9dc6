#pragma once
// Mesh files by extension: .obj, .ply and .stl are read and written, .off read, .glb (glTF 2.0
// binary) written. The one entry point for the rest of Mensura; the per-format files (ObjFile,
// PlyFile, OffFile, StlFile, GlbFile) hold the parsers and encoders. Exports in another unit
// or axis convention go through core/io/MeshExport.h, which ends here. Every read is validated (see MeshContents.h and MeshValidation.h) and every
// write goes through AtomicFile.

#include "core/io/MeshContents.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace mensura {

enum class MeshFormat { Obj, Ply, Off, Stl, Glb };

// The format of a path's extension (case-insensitive), or nullopt if it is none of ours.
std::optional<MeshFormat> meshFormatOf(const std::filesystem::path& path);

// Reads, triangulates and validates a mesh file.
// path:    in, an .obj, .ply, .off or .stl file
// options: in, limits and whether non-manifold edges are an error
// Throws InputError naming the file, the line or element where known, and the reason.
MeshContents readMeshContents(const std::filesystem::path& path,
                              const MeshReadOptions& options = {});

// The same from bytes in memory (tests, fuzzing, archives).
// bytes:  in, the whole file; source: in, the name used in messages; format: in
MeshContents readMeshBuffer(std::string_view bytes, const std::string& source, MeshFormat format,
                            const MeshReadOptions& options = {});

// Just the triangle mesh.
// report: out, optional: what was triangulated, non-manifold edges, warnings
TriangleMesh readMesh(const std::filesystem::path& path, const MeshReadOptions& options = {},
                      MeshReadReport* report = nullptr);

// Writes an .obj, .ply, .stl (binary) or .glb file atomically (a failure leaves any old file
// untouched).
// path:    in, the target; its extension chooses the format
// mesh:    in, checked first: finite coordinates, indices in range, colours and normals one
//          row per vertex
// options: in, PLY encoding and precision, optional colours and normals, unit and up comments
// Throws InputError naming the path for an unsupported extension, an invalid mesh or an OS error.
void writeMesh(const std::filesystem::path& path, const TriangleMesh& mesh,
               const MeshWriteOptions& options = {});

// The bytes writeMesh would write (for tests and seeds). format: in, not Off.
std::string encodeMesh(const TriangleMesh& mesh, MeshFormat format,
                       const MeshWriteOptions& options = {});

} // namespace mensura
