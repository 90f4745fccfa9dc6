// mensura-cli convert: one mesh to another format, unit or up axis, vertex order kept (so the
// subjects of a registered set stay registered). For bringing scans in another unit into a
// training set (millimetres), and for exporting a body to another tool's convention.
#include "CommandLine.h"
#include "ExportFlags.h"
#include "Subcommands.h"

#include "core/io/MeshExport.h"

#include <cstdio>

namespace mensura::cli {

int runConvert(int argc, char** argv) {
  CommandLine cl("mensura-cli convert",
                 "write a mesh in another format, unit or up axis, keeping its vertices and faces\n"
                 "in order (registered scans stay registered)");
  cl.option("in", "FILE", "mesh to read: .obj, .ply, .off or .stl")
      .option("out", "FILE", "mesh to write: .obj, .ply, .stl (binary) or .glb (glTF 2.0)")
      .option("from-units", "mm|cm|m|in", "unit of the mesh read", "mm")
      .option("from-up", "AXIS", "its up axis: x, y, z, -x, -y or -z", "y")
      .option("from-front", "AXIS", "the direction its body faces, perpendicular to --from-up", "z");
  addExportFlags(cl);
  cl.flag("quiet", "print nothing but errors");
  if (!cl.parse(argc, argv)) return 0;
  const std::string in = cl.required("in"), out = cl.required("out");
  if (!isWritableMesh(out))
    throw UsageError(std::string("--out must end in ") + writableMeshExtensions + ", not '" +
                     out + "'");
  const std::optional<LengthUnit> fromUnit = lengthUnitFromString(cl.text("from-units"));
  if (!fromUnit)
    throw UsageError("--from-units must be mm, cm, m or in, not '" + cl.text("from-units") + "'");
  const BodyAxes axes{signedAxisOption(cl.text("from-up"), "from-up"),
                      signedAxisOption(cl.text("from-front"), "from-front")};
  if (axes.up.dot(axes.front) != 0.0)
    throw UsageError("--from-front must be perpendicular to --from-up");
  ExportOptions options = exportOptions(cl);
  resolveExportSpace(out, *meshFormatOf(out), options); // glTF: metres, +Y, before reading

  MeshContents contents = readMeshContents(in);
  contents.mesh.vertices *= millimetresPer(*fromUnit);
  if (contents.colours.rows() > 0) options.colours = &contents.colours;
  exportMesh(out, contents.mesh, axes, options);
  if (!cl.given("quiet")) {
    const ExportSpace space = resolveExportSpace(out, *meshFormatOf(out), options);
    std::printf("%s: %d vertices, %d triangles, in %s with %s up\n", out.c_str(),
                contents.mesh.vertexCount(), contents.mesh.faceCount(), symbol(space.unit),
                upAxisName(axes, space.up).c_str());
  }
  return 0;
}

} // namespace mensura::cli
