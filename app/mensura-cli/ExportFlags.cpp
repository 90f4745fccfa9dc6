#include "ExportFlags.h"

namespace mensura::cli {

void addExportFlags(CommandLine& cl) {
  cl.option("units", "mm|cm|m|in",
            "unit of the written mesh (default: mm; glTF is always m); written into the file "
            "where the format has room")
      .option("up", "y|z",
              "turn the body so its up axis is +Y (front +Z: glTF, Maya, game engines) or +Z "
              "(front -Y: Blender, CAD); default: the set's own axes (glTF: always y)")
      .flag("no-normals", "leave out the vertex normals of OBJ, PLY and glTF");
}

ExportOptions exportOptions(const CommandLine& cl) {
  ExportOptions options;
  if (cl.given("units")) {
    options.unit = lengthUnitFromString(cl.text("units"));
    if (!options.unit) throw UsageError("--units must be mm, cm, m or in, not '" + cl.text("units") + "'");
  }
  if (cl.given("up")) {
    options.up = exportUpFromString(cl.text("up"));
    if (!options.up) throw UsageError("--up must be y or z, not '" + cl.text("up") + "'");
  }
  options.normals = !cl.given("no-normals");
  return options;
}

Eigen::Vector3d signedAxisOption(const std::string& text, const std::string& option) {
  if (const std::optional<Eigen::Vector3d> axis = signedAxisFromString(text)) return *axis;
  throw UsageError("--" + option + " must be x, y, z, -x, -y or -z, not '" + text + "'");
}

bool isWritableMesh(const std::filesystem::path& path) {
  const std::optional<MeshFormat> format = meshFormatOf(path);
  return format && *format != MeshFormat::Off;
}

} // namespace mensura::cli
