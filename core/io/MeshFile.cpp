#include "core/io/MeshFile.h"

#include "core/common/InputError.h"
#include "core/io/AtomicFile.h"
#include "core/io/FileBytes.h"
#include "core/io/GlbFile.h"
#include "core/io/ObjFile.h"
#include "core/io/OffFile.h"
#include "core/io/PlyFile.h"
#include "core/io/StlFile.h"

#include <algorithm>
#include <cctype>

namespace mensura {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

MeshFormat requireFormat(const std::filesystem::path& path, bool forWriting) {
  const std::optional<MeshFormat> format = meshFormatOf(path);
  const std::string extension = path.extension().string();
  const std::string known = forWriting ? "; Mensura writes .obj, .ply, .stl and .glb"
                                       : "; Mensura reads .obj, .ply, .off and .stl";
  if (!format)
    throw InputError(path.string(), (extension.empty() ? std::string("no file extension")
                                                       : "unknown mesh extension '" + extension +
                                                             "'") +
                                        known);
  if (forWriting ? *format == MeshFormat::Off : *format == MeshFormat::Glb)
    throw InputError(path.string(), "Mensura does not " +
                                        std::string(forWriting ? "write" : "read") + " '" +
                                        extension + "' files" + known);
  return *format;
}

// A writer must not produce a file its own reader refuses.
void checkWritable(const TriangleMesh& mesh, const MeshWriteOptions& options,
                   const std::string& target) {
  if (!mesh.vertices.allFinite())
    throw InputError(target, "cannot write a mesh with NaN or infinite coordinates");
  if (mesh.faceCount() > 0 &&
      (mesh.faces.minCoeff() < 0 || mesh.faces.maxCoeff() >= mesh.vertexCount()))
    throw InputError(target, "cannot write a mesh whose faces refer to missing vertices");
  if (options.colours && options.colours->rows() != mesh.vertices.rows())
    throw InputError(target, "cannot write " + std::to_string(options.colours->rows()) +
                                 " colours for " + std::to_string(mesh.vertexCount()) +
                                 " vertices");
  if (options.normals &&
      (options.normals->rows() != mesh.vertices.rows() || !options.normals->allFinite()))
    throw InputError(target, "cannot write " + std::to_string(options.normals->rows()) +
                                 " normals (finite, one per vertex) for " +
                                 std::to_string(mesh.vertexCount()) + " vertices");
  for (const std::string* text : {&options.unit, &options.up})
    if (text->find_first_of("\r\n") != std::string::npos)
      throw InputError(target, "a unit or axis name cannot hold a line break");
}

std::string encode(const TriangleMesh& mesh, MeshFormat format, const MeshWriteOptions& options) {
  switch (format) {
  case MeshFormat::Obj:
    return encodeObj(mesh, options);
  case MeshFormat::Ply:
    return encodePly(mesh, options);
  case MeshFormat::Stl:
    return encodeStl(mesh, options);
  case MeshFormat::Glb:
    return encodeGlb(mesh, options);
  case MeshFormat::Off:
    break;
  }
  throw InputError("mesh", "Mensura writes .obj, .ply, .stl and .glb only");
}

} // namespace

std::optional<MeshFormat> meshFormatOf(const std::filesystem::path& path) {
  const std::string extension = lowerExtension(path);
  if (extension == ".obj") return MeshFormat::Obj;
  if (extension == ".ply") return MeshFormat::Ply;
  if (extension == ".off") return MeshFormat::Off;
  if (extension == ".stl") return MeshFormat::Stl;
  if (extension == ".glb") return MeshFormat::Glb;
  return std::nullopt;
}

MeshContents readMeshBuffer(std::string_view bytes, const std::string& source, MeshFormat format,
                            const MeshReadOptions& options) {
  if (bytes.size() > options.limits.maxFileBytes)
    throw InputError(source, "too large: " + std::to_string(bytes.size()) + " bytes, limit " +
                                 std::to_string(options.limits.maxFileBytes));
  if (bytes.empty()) throw InputError(source, "empty file");
  // Editors on Windows may start a text file with a UTF-8 byte order mark. A binary STL's free
  // header may start with anything, so there only before "solid".
  constexpr std::string_view bom = "\xEF\xBB\xBF";
  if (bytes.starts_with(bom) &&
      (format != MeshFormat::Stl || bytes.substr(bom.size()).starts_with("solid")))
    bytes.remove_prefix(bom.size());
  switch (format) {
  case MeshFormat::Obj:
    return readObj(bytes, source, options);
  case MeshFormat::Ply:
    return readPly(bytes, source, options);
  case MeshFormat::Off:
    return readOff(bytes, source, options);
  case MeshFormat::Stl:
    return readStl(bytes, source, options);
  case MeshFormat::Glb:
    break;
  }
  throw InputError(source, "Mensura does not read this mesh format");
}

MeshContents readMeshContents(const std::filesystem::path& path, const MeshReadOptions& options) {
  const MeshFormat format = requireFormat(path, false);
  const std::string bytes = readFileBytes(path, options.limits.maxFileBytes);
  return readMeshBuffer(bytes, path.string(), format, options);
}

TriangleMesh readMesh(const std::filesystem::path& path, const MeshReadOptions& options,
                      MeshReadReport* report) {
  MeshContents contents = readMeshContents(path, options);
  if (report) *report = std::move(contents.report);
  return std::move(contents.mesh);
}

void writeMesh(const std::filesystem::path& path, const TriangleMesh& mesh,
               const MeshWriteOptions& options) {
  const MeshFormat format = requireFormat(path, true);
  checkWritable(mesh, options, path.string());
  writeFileAtomically(path, encode(mesh, format, options));
}

std::string encodeMesh(const TriangleMesh& mesh, MeshFormat format,
                       const MeshWriteOptions& options) {
  checkWritable(mesh, options, "mesh");
  return encode(mesh, format, options);
}

} // namespace mensura
