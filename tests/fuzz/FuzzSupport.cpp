#include "tests/fuzz/FuzzSupport.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <typeinfo>

namespace mensura::fuzz {

void require(bool condition, const std::string& what) {
  if (!condition) throw Defect(what);
}

namespace {

void checkRoundTrip(const MeshContents& contents, MeshFormat format, const char* name) {
  MeshWriteOptions options;
  if (contents.colours.rows() > 0) options.colours = &contents.colours;
  const std::string bytes = encodeMesh(contents.mesh, format, options);
  MeshContents again;
  try {
    again = readMeshBuffer(bytes, std::string("round trip.") + name, format);
  } catch (const InputError& e) {
    throw Defect(std::string("Mensura's ") + name + " reader refuses what its writer wrote: " +
                 e.what());
  }
  require(again.mesh.vertices == contents.mesh.vertices,
          std::string("vertices change in a round trip through ") + name);
  require(again.mesh.faces == contents.mesh.faces,
          std::string("faces change in a round trip through ") + name);
  require(again.colours == contents.colours,
          std::string("colours change in a round trip through ") + name);
}

} // namespace

void checkMeshContents(const MeshContents& contents, MeshFormat format) {
  const TriangleMesh& mesh = contents.mesh;
  const Eigen::Index n = mesh.vertices.rows();
  const Eigen::Index f = mesh.faces.rows();
  require(n > 0 && f > 0, "a mesh without vertices or faces was accepted");
  require(mesh.vertices.allFinite(), "a non-finite coordinate was accepted");
  require(mesh.faces.minCoeff() >= 0 && mesh.faces.maxCoeff() < n,
          "a face index out of range was accepted");
  for (Eigen::Index t = 0; t < f; ++t)
    require(mesh.faces(t, 0) != mesh.faces(t, 1) && mesh.faces(t, 1) != mesh.faces(t, 2) &&
                mesh.faces(t, 0) != mesh.faces(t, 2),
            "a triangle with a repeated corner was accepted");
  require(contents.colours.rows() == 0 || contents.colours.rows() == n,
          "colours for some vertices only");
  require(contents.sourcePolygon.size() == static_cast<std::size_t>(f),
          "sourcePolygon is not one entry per triangle");
  for (std::size_t t = 0; t < contents.sourcePolygon.size(); ++t)
    require(contents.sourcePolygon[t] >= 0 &&
                (t == 0 || contents.sourcePolygon[t] >= contents.sourcePolygon[t - 1]),
            "sourcePolygon is not an increasing polygon index");
  if (format == MeshFormat::Obj) {
    require(contents.triangleGroups.size() == static_cast<std::size_t>(f),
            "OBJ triangleGroups is not one entry per triangle");
    for (const int g : contents.triangleGroups)
      require(g >= 0 && static_cast<std::size_t>(g) < contents.groupNames.size(),
              "an OBJ triangle's group is not in groupNames");
  }
  checkRoundTrip(contents, MeshFormat::Ply, "ply");
  checkRoundTrip(contents, MeshFormat::Obj, "obj");
}

int runTarget(void (*target)(std::string_view), const std::uint8_t* data, std::size_t size) {
  try {
    target(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n*** DEFECT: %s escaped: %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "\n*** DEFECT: a non-std exception escaped\n");
    std::abort();
  }
  return 0;
}

} // namespace mensura::fuzz
