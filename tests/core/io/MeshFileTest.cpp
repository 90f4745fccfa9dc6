#include "core/io/MeshFile.h"

#include "MeshTestSupport.h"
#include "core/io/FileBytes.h"

#include <QtTest>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace fs = std::filesystem;
using namespace mensura;
using mensura::test::expectInputError;
using mensura::test::meshData;

class MeshFileTest : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  fs::path temp(const std::string& name) const {
    return fs::path(dir_.path().toStdString()) / name;
  }

private slots:
  void dispatchesByExtension_data() {
    QTest::addColumn<QString>("file");
    for (const char* file : {"cube-quads.obj", "cube-ascii.ply", "cube-binary-be.ply", "cube.off",
                             "cube-ascii.stl", "cube-binary.stl"})
      QTest::newRow(file) << file;
  }
  void dispatchesByExtension() {
    QFETCH(QString, file);
    MeshReadReport report;
    const TriangleMesh mesh = readMesh(meshData(file), {}, &report);
    QCOMPARE(mesh.vertexCount(), 8);
    QCOMPARE(mesh.faceCount(), 12);
    QCOMPARE(report.boundaryEdges, 0L);
    if (!file.endsWith(".stl")) { // STL numbers its welded vertices by first appearance
      QCOMPARE(mesh.vertices, test::unitCube().vertices);
      QCOMPARE(mesh.faces, test::unitCube().faces);
      QCOMPARE(report.polygonsTriangulated, 6);
    }
  }

  void extensionsAreCaseInsensitive() {
    QCOMPARE(meshFormatOf("A/B.OBJ"), std::optional(MeshFormat::Obj));
    QCOMPARE(meshFormatOf("scan.Ply"), std::optional(MeshFormat::Ply));
    QCOMPARE(meshFormatOf("x.StL"), std::optional(MeshFormat::Stl));
    QCOMPARE(meshFormatOf("x.off"), std::optional(MeshFormat::Off));
    QVERIFY(!meshFormatOf("x.obj.gz"));
    const fs::path upper = temp("CUBE.OBJ");
    fs::copy_file(meshData("cube-quads.obj"), upper, fs::copy_options::overwrite_existing);
    QCOMPARE(readMesh(upper).faceCount(), 12);
  }

  void refusesWhatIsNotAMeshFile() {
    expectInputError([] { readMesh("body.xyz"); }, "body.xyz", "unknown mesh extension '.xyz'", -1);
    expectInputError([] { readMesh("body"); }, "body", "no file extension", -1);
    expectInputError([&] { readMesh(temp("missing.obj")); }, "missing.obj", "file not found", -1);
    fs::create_directories(temp("folder.ply"));
    expectInputError([&] { readMesh(temp("folder.ply")); }, "folder.ply", "is a folder", -1);
  }

  void refusesFilesPastTheByteLimit() {
    MeshReadOptions options;
    options.limits.maxFileBytes = 100;
    expectInputError([&] { readMesh(meshData("cube-binary-le.ply"), options); },
                     "cube-binary-le.ply", "too large: 804 bytes, limit 100", -1);
    expectInputError(
        [&] { readMeshBuffer(std::string(101, ' '), "mem.obj", MeshFormat::Obj, options); },
        "mem.obj", "too large: 101 bytes, limit 100", -1);
  }

  void readsFromMemory() {
    const MeshContents c =
        readMeshBuffer("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "<memory>", MeshFormat::Obj);
    QCOMPARE(c.mesh.faceCount(), 1);
    expectInputError([] { readMeshBuffer("", "fuzz-input", MeshFormat::Stl); }, "fuzz-input",
                     "empty file", -1);
  }

  void skipsTheTopologyOfKnownFaces() {
    // A training set's subjects share its validated template's faces.
    const TriangleMesh cube = test::unitCube();
    MeshReadOptions options;
    options.validatedFaces = &cube.faces;
    MeshReadReport report;
    readMesh(meshData("cube-binary-le.ply"), options, &report);
    QVERIFY(!report.topologyChecked);
    const Faces other = cube.faces.topRows(11);
    options.validatedFaces = &other;
    readMesh(meshData("cube-binary-le.ply"), options, &report);
    QVERIFY(report.topologyChecked);
    QCOMPARE(report.boundaryEdges, 0L);
    // Known faces are no excuse for missing vertices.
    const Faces beyond = (Faces(1, 3) << 0, 1, 5).finished();
    options.validatedFaces = &beyond;
    expectInputError(
        [&] {
          readMeshBuffer("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 6\n", "t.obj", MeshFormat::Obj, options);
        },
        "t.obj", "refers to vertex 6, but there are only 3 vertices", 4);
  }

  void skipsAUtf8ByteOrderMark() {
    const std::string bom = "\xEF\xBB\xBF";
    const std::string obj = bom + "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    QCOMPARE(readMeshBuffer(obj, "bom.obj", MeshFormat::Obj).mesh.faceCount(), 1);
    const std::string ply = bom + readFileBytes(meshData("cube-ascii.ply"), 1 << 20);
    QCOMPARE(readMeshBuffer(ply, "bom.ply", MeshFormat::Ply).mesh.faceCount(), 12);
    const std::string stl = bom + readFileBytes(meshData("cube-ascii.stl"), 1 << 20);
    QCOMPARE(readMeshBuffer(stl, "bom.stl", MeshFormat::Stl).mesh.faceCount(), 12);
  }

  void writesAndReadsBackEachFormat_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<bool>("binary");
    QTest::newRow("obj") << "out.obj" << false;
    QTest::newRow("binary ply") << "out.ply" << true;
    QTest::newRow("ascii ply") << "out-ascii.ply" << false;
  }
  void writesAndReadsBackEachFormat() {
    QFETCH(QString, name);
    QFETCH(bool, binary);
    TriangleMesh mesh = test::unitCube();
    mesh.vertices *= 0.1; // not exactly representable
    MeshWriteOptions options;
    options.binary = binary;
    const fs::path path = temp(name.toStdString());
    writeMesh(path, mesh, options);
    const TriangleMesh back = readMesh(path);
    QCOMPARE(back.vertices, mesh.vertices);
    QCOMPARE(back.faces, mesh.faces);
    QCOMPARE(encodeMesh(mesh, *meshFormatOf(path), options), readFileBytes(path, 1 << 20));
  }

  void refusesToWriteWhatItCouldNotRead() {
    const fs::path path = temp("keep.obj");
    std::ofstream(path) << "the old file";
    TriangleMesh mesh = test::unitCube();
    mesh.vertices(2, 2) = std::numeric_limits<double>::quiet_NaN();
    expectInputError([&] { writeMesh(path, mesh); }, "keep.obj", "NaN", -1);
    mesh = test::unitCube();
    mesh.faces(3, 1) = 8;
    expectInputError([&] { writeMesh(path, mesh); }, "keep.obj", "missing vertices", -1);
    const VertexColours tooFew(3, 3);
    MeshWriteOptions options;
    options.colours = &tooFew;
    expectInputError([&] { writeMesh(path, test::unitCube(), options); }, "keep.obj",
                     "3 colours for 8 vertices", -1);
    const Vertices nanNormals = Vertices::Constant(8, 3, std::numeric_limits<double>::quiet_NaN());
    MeshWriteOptions badNormals;
    badNormals.normals = &nanNormals;
    expectInputError([&] { writeMesh(path, test::unitCube(), badNormals); }, "keep.obj",
                     "normals (finite, one per vertex)", -1);
    expectInputError([&] { writeMesh(temp("out.off"), test::unitCube()); }, "out.off",
                     "Mensura does not write '.off' files; Mensura writes .obj, .ply, .stl and .glb",
                     -1);
    QCOMPARE(readFileBytes(path, 100), std::string("the old file"));
  }

  // Every prefix and thousands of random corruptions of each format: each read either
  // succeeds or throws InputError; nothing else escapes, nothing crashes (ASan checks memory).
  void corruptedFilesGiveOnlyInputErrors_data() {
    QTest::addColumn<QString>("file");
    for (const char* file :
         {"cube-quads.obj", "cube-ascii.ply", "cube-binary-le.ply", "cube-binary-be.ply",
          "cube.off", "coloured-triangle.off", "cube-ascii.stl", "cube-binary.stl"})
      QTest::newRow(file) << file;
  }
  void corruptedFilesGiveOnlyInputErrors() {
    QFETCH(QString, file);
    const std::string original = readFileBytes(meshData(file), 1 << 20);
    const MeshFormat format = *meshFormatOf(meshData(file));
    int accepted = 0, refused = 0;
    const auto attempt = [&](std::string_view bytes) {
      try {
        const MeshContents c = readMeshBuffer(bytes, "corrupt", format);
        QVERIFY(c.mesh.faceCount() > 0);
        QVERIFY(c.mesh.faces.minCoeff() >= 0 && c.mesh.faces.maxCoeff() < c.mesh.vertexCount());
        QVERIFY(c.mesh.vertices.allFinite());
        ++accepted;
      } catch (const InputError&) {
        ++refused;
      }
    };
    for (std::size_t size = 0; size < original.size(); ++size)
      attempt(std::string_view(original).substr(0, size));
    std::mt19937 random(12345);
    const char interesting[] = {'\0', '\n', '\r', ' ', '-',    '9',
                                '.',  'e',  '/',  '#', '\xff', '\x80'};
    for (int round = 0; round < 3000; ++round) {
      std::string bytes = original;
      const int edits = 1 + static_cast<int>(random() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = random() % bytes.size();
        switch (random() % 3) {
        case 0:
          bytes[at] = static_cast<char>(random());
          break;
        case 1:
          bytes[at] = interesting[random() % sizeof interesting];
          break;
        default:
          bytes.erase(at, 1 + random() % 8);
          break;
        }
        if (bytes.empty()) bytes.push_back('x');
      }
      attempt(bytes);
    }
    QVERIFY(refused > 0);
    QVERIFY(accepted > 0); // some corruptions (a digit changed) are still valid meshes
  }
};

QTEST_APPLESS_MAIN(MeshFileTest)
#include "MeshFileTest.moc"
