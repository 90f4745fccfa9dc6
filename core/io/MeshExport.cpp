#include "core/io/MeshExport.h"

#include "core/common/InputError.h"
#include "core/mesh/VertexNormals.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

namespace mensura {
namespace {

// Columns: up, front and their cross product; orthonormal (front is made perpendicular).
Eigen::Matrix3d frame(const Eigen::Vector3d& up, const Eigen::Vector3d& front) {
  const Eigen::Vector3d u = up.normalized();
  const Eigen::Vector3d f = (front - front.dot(u) * u).normalized();
  Eigen::Matrix3d m;
  m.col(0) = u;
  m.col(1) = f;
  m.col(2) = u.cross(f);
  return m;
}

} // namespace

const char* toString(ExportUp up) {
  switch (up) {
  case ExportUp::AsIs:
    return "as-is";
  case ExportUp::Y:
    return "y";
  case ExportUp::Z:
    return "z";
  }
  return "as-is";
}

std::optional<ExportUp> exportUpFromString(const std::string& text) {
  if (text == "y") return ExportUp::Y;
  if (text == "z") return ExportUp::Z;
  return std::nullopt;
}

std::optional<Eigen::Vector3d> signedAxisFromString(const std::string& text) {
  const bool negative = text.size() == 2 && text[0] == '-';
  if (text.size() != (negative ? 2u : 1u) || text.back() < 'x' || text.back() > 'z')
    return std::nullopt;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[text.back() - 'x'] = negative ? -1.0 : 1.0;
  return v;
}

Eigen::Matrix3d exportRotation(const BodyAxes& axes, ExportUp up) {
  switch (up) {
  case ExportUp::AsIs:
    return Eigen::Matrix3d::Identity();
  case ExportUp::Y:
    return frame(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()) *
           frame(axes.up, axes.front).transpose();
  case ExportUp::Z:
    return frame(Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()) *
           frame(axes.up, axes.front).transpose();
  }
  return Eigen::Matrix3d::Identity();
}

TriangleMesh toExportSpace(const TriangleMesh& mesh, const BodyAxes& axes, LengthUnit unit,
                           ExportUp up) {
  TriangleMesh out{mesh.vertices, mesh.faces};
  if (up != ExportUp::AsIs) out.vertices = mesh.vertices * exportRotation(axes, up).transpose();
  // Division, not multiplication by the inverse: 1 mm is then exactly 0.001 m as a double.
  if (unit != LengthUnit::Millimetre) out.vertices /= millimetresPer(unit);
  return out;
}

std::string upAxisName(const BodyAxes& axes, ExportUp up) {
  const Eigen::Vector3d u = exportRotation(axes, up) * axes.up.normalized();
  for (int k = 0; k < 3; ++k)
    if (std::abs(u[k]) == 1.0) return std::string(u[k] > 0 ? "+" : "-") + "xyz"[k];
  char text[96];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", u.x(), u.y(), u.z());
  return text;
}

ExportSpace resolveExportSpace(const std::filesystem::path& path, MeshFormat format,
                               const ExportOptions& options) {
  if (format == MeshFormat::Glb) {
    if (options.unit.value_or(LengthUnit::Metre) != LengthUnit::Metre ||
        options.up.value_or(ExportUp::Y) != ExportUp::Y)
      throw InputError(path.string(), "glTF is always in metres with +Y up (the glTF 2.0 "
                                      "specification); leave the unit and axis out, or choose "
                                      "m and y");
    return {LengthUnit::Metre, ExportUp::Y};
  }
  return {options.unit.value_or(LengthUnit::Millimetre), options.up.value_or(ExportUp::AsIs)};
}

void exportMesh(const std::filesystem::path& path, const TriangleMesh& mesh, const BodyAxes& axes,
                const ExportOptions& options) {
  const std::optional<MeshFormat> format = meshFormatOf(path);
  if (!format || *format == MeshFormat::Off) {
    writeMesh(path, mesh); // refuses the extension with the usual message
    return;
  }
  const ExportSpace space = resolveExportSpace(path, *format, options);
  const TriangleMesh out = toExportSpace(mesh, axes, space.unit, space.up);
  MeshWriteOptions write;
  write.colours = options.colours;
  write.unit = symbol(space.unit);
  write.up = upAxisName(axes, space.up);
  Vertices normals;
  if (options.normals && *format != MeshFormat::Stl) {
    normals = vertexNormals(out);
    write.normals = &normals;
  }
  writeMesh(path, out, write);
}

} // namespace mensura
