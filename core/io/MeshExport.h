#pragma once
// Exporting a body for other tools: Blender and game engines (glTF: metres, +Y up), CAD and
// printing (STL), garment CAD (OBJ in cm or mm), viewers (PLY, OBJ). Inside Mensura bodies are
// in millimetres in their training set's own axes; an export may change the unit and turn the
// body so that another convention's axis points up, and writes vertex normals and the unit
// wherever the format has room for them. The default keeps millimetres and the set's axes,
// except for glTF, which is always metres with +Y up (the glTF 2.0 specification).
//
// The conventions: "y" puts the body's up on +Y and its front on +Z (glTF, Maya, most game
// engines); "z" puts up on +Z and the front on -Y (Blender, 3ds Max, most CAD). Both are
// rotations, never mirrors, so a body stays a body and faces stay outward. For a set with
// axis-aligned up and front the rotation only permutes and negates coordinates: exact.

#include "core/common/LengthUnit.h"
#include "core/io/MeshContents.h"
#include "core/io/MeshFile.h"

#include <filesystem>
#include <optional>
#include <string>

namespace mensura {

enum class ExportUp { AsIs, Y, Z };

const char* toString(ExportUp up);                                 // "as-is", "y", "z"
std::optional<ExportUp> exportUpFromString(const std::string& text);   // "y" or "z"

// "x", "y", "z", "-x", "-y" or "-z" (a training-set manifest's spelling) as a unit vector.
std::optional<Eigen::Vector3d> signedAxisFromString(const std::string& text);

// The set's axes (MeasurementSet::up and ::front): up from the feet to the head, and the
// direction the body faces; unit and perpendicular.
struct BodyAxes {
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d front = Eigen::Vector3d::UnitZ();
};

struct ExportOptions {
  std::optional<LengthUnit> unit; // unset: millimetres (metres for glTF)
  std::optional<ExportUp> up;     // unset: as the set has it (+Y up for glTF)
  bool normals = true;            // OBJ vn, PLY nx ny nz, glTF NORMAL (STL always has its own)
  const VertexColours* colours = nullptr; // optional, one row per vertex (OBJ, PLY, glTF)
};

// The rotation that takes `axes` to the convention `up` (identity for AsIs).
Eigen::Matrix3d exportRotation(const BodyAxes& axes, ExportUp up);

// The mesh as it will be written: turned by exportRotation, then divided by millimetresPer.
TriangleMesh toExportSpace(const TriangleMesh& mesh, const BodyAxes& axes, LengthUnit unit,
                           ExportUp up);

// The up axis a file's coordinates have after the export, as written into it: "+y", "-z", or
// "(x, y, z)" for an axis that is none of the six.
std::string upAxisName(const BodyAxes& axes, ExportUp up);

// The unit and axis an export to `format` uses. Throws InputError naming `path` when glTF is
// asked for another unit than metres or another up axis than Y.
struct ExportSpace {
  LengthUnit unit;
  ExportUp up;
};
ExportSpace resolveExportSpace(const std::filesystem::path& path, MeshFormat format,
                               const ExportOptions& options);

// Writes `mesh` (mm, in `axes`) to `path` (.obj, .ply, .stl or .glb, by its extension) in the
// unit and axes the options ask for, with normals, colours and the unit in the file.
// Throws InputError naming the path (unknown extension, glTF with other units, an OS error).
void exportMesh(const std::filesystem::path& path, const TriangleMesh& mesh, const BodyAxes& axes,
                const ExportOptions& options = {});

} // namespace mensura
