// mensura-cli bench --suite mesh-io: how fast meshes are read and written (a training
// set of 300 x 30k vertices must load in seconds). Times, as medians, reading each format from a
// file (whole read: file, parse, triangulate, validate), parsing alone from memory, encoding,
// and the complete atomic write (temporary file, fsync, rename), on the body-sized test mesh or
// on a given mesh.
#include "Benchmark.h"
#include "CommandLine.h"

#include "core/io/MeshFile.h"
#include "core/mesh/AnalyticShapes.h"
#include "core/mesh/MeshValidation.h"

#include <cstdio>
#include <filesystem>
#include <random>

namespace mensura::cli {
namespace {

namespace fs = std::filesystem;

struct Variant {
  const char* name;
  const char* file;
  bool binary;
  bool singlePrecision;
};

constexpr Variant variants[] = {
    {"PLY binary, double", "mesh.ply", true, false},
    {"PLY binary, float", "mesh-float.ply", true, true},
    {"PLY ASCII, double", "mesh-ascii.ply", false, false},
    {"OBJ", "mesh.obj", false, false},
};

struct TemporaryFolder {
  fs::path path;
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

} // namespace

int runBenchMeshIo(int argc, char** argv) {
  CommandLine cl("mensura-cli bench --suite mesh-io",
                 "time reading and writing OBJ and PLY (medians of --repeats runs)");
  cl.option("mesh", "FILE", "the mesh to time (default: the body-sized test mesh)")
      .option("vertices", "N", "test mesh: vertices (about)", "30000")
      .option("repeats", "N", "timed runs of each step (after one warm-up)", "21");
  if (!cl.parse(argc, argv)) return 0;
  const int repeats = cl.integer("repeats");
  if (repeats < 1) throw UsageError("--repeats must be at least 1");

  const TriangleMesh mesh =
      cl.given("mesh") ? readMesh(cl.text("mesh")) : bodySizedTestMesh(cl.integer("vertices"));
  std::printf("mesh: %d vertices, %d triangles; %d repeats, median [min, max] in ms\n",
              mesh.vertexCount(), mesh.faceCount(), repeats);

  TemporaryFolder folder{fs::temp_directory_path() /
                         ("mensura-bench-mesh-io-" + std::to_string(std::random_device{}()))};
  fs::create_directories(folder.path);
  const auto print = [](const char* what, const Timing& t) {
    std::printf("  %-34s %9.3f [%.3f, %.3f]\n", what, t.medianMs, t.minMs, t.maxMs);
  };
  print("validateMesh alone",
        timeRepeated(repeats, [&] { validateMesh(mesh.vertices, mesh.faces); }));
  for (const Variant& variant : variants) {
    const fs::path path = folder.path / variant.file;
    MeshWriteOptions options;
    options.binary = variant.binary;
    options.singlePrecision = variant.singlePrecision;
    const MeshFormat format = *meshFormatOf(path);
    writeMesh(path, mesh, options);
    const std::string bytes = encodeMesh(mesh, format, options);
    std::printf("%s (%.2f MB)\n", variant.name, static_cast<double>(bytes.size()) / 1e6);
    print("read file (parse + validate)", timeRepeated(repeats, [&] { readMesh(path); }));
    print("parse + validate from memory",
          timeRepeated(repeats, [&] { readMeshBuffer(bytes, "mesh", format); }));
    print("encode to memory", timeRepeated(repeats, [&] { encodeMesh(mesh, format, options); }));
    print("atomic write (with fsync)",
          timeRepeated(repeats, [&] { writeMesh(path, mesh, options); }));
  }
  return 0;
}

} // namespace mensura::cli
