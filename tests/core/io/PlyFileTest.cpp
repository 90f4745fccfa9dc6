#include "core/io/PlyFile.h"

#include "MeshTestSupport.h"
#include "core/io/FileBytes.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <sstream>

using namespace mensura;
using mensura::test::expectInputError;
using mensura::test::meshData;

namespace {

MeshContents readPlyFile(const QString& name, const MeshReadOptions& options = {}) {
  const std::string path = meshData(name);
  return readPly(readFileBytes(path, options.limits.maxFileBytes), path, options);
}

std::string encode(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  std::ostringstream out(std::ios::binary);
  writePly(out, mesh, options);
  return out.str();
}

// A curved open surface with coordinates that need all 17 digits.
TriangleMesh wavySheet(int n) {
  TriangleMesh mesh;
  mesh.vertices.resize(n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      mesh.vertices.row(j * n + i) << std::sqrt(2.0) * i, j / 3.0,
          std::sin(i * 0.7) * std::exp(j * 0.01);
  mesh.faces.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      mesh.faces.row(f++) << a, a + 1, a + n + 1;
      mesh.faces.row(f++) << a, a + n + 1, a + n;
    }
  return mesh;
}

VertexColours rainbow(int n) {
  VertexColours colours(n, 3);
  for (int v = 0; v < n; ++v)
    colours.row(v) << v % 256, (v * 7) % 256, 255 - v % 256;
  return colours;
}

} // namespace

class PlyFileTest : public QObject {
  Q_OBJECT
private slots:
  void readsEveryEncodingOfTheCube_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("ascii, with normals, a face flag and an edge element") << "cube-ascii.ply";
    QTest::newRow("ascii with CRLF line endings") << "cube-ascii-crlf.ply";
    QTest::newRow("binary little-endian, int counts, uint indices") << "cube-binary-le.ply";
    QTest::newRow("binary big-endian") << "cube-binary-be.ply";
  }
  void readsEveryEncodingOfTheCube() {
    QFETCH(QString, file);
    const MeshContents c = readPlyFile(file);
    const TriangleMesh cube = test::unitCube();
    QCOMPARE(c.mesh.vertices, cube.vertices);
    QCOMPARE(c.mesh.faces, cube.faces); // each quad fanned from its first corner
    QCOMPARE(c.report.polygonsTriangulated, 6);
    QCOMPARE(c.sourcePolygon, (std::vector<int>{0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5}));
    QCOMPARE(c.report.boundaryEdges, 0L);
    QCOMPARE(c.report.inconsistentEdges, 0L);
    QVERIFY(c.triangleGroups.empty());
    QCOMPARE(c.colours.rows(), Eigen::Index{8});
    QCOMPARE(int(c.colours(0, 0)), 255);
    QCOMPARE(int(c.colours(7, 0)), 10);
    QCOMPARE(int(c.colours(7, 1)), 20);
    QCOMPARE(int(c.colours(7, 2)), 30);
  }

  void roundTripsExactly_data() {
    QTest::addColumn<bool>("binary");
    QTest::addColumn<bool>("bigEndian");
    QTest::newRow("binary little-endian") << true << false;
    QTest::newRow("binary big-endian") << true << true;
    QTest::newRow("ascii") << false << false;
  }
  void roundTripsExactly() {
    QFETCH(bool, binary);
    QFETCH(bool, bigEndian);
    const TriangleMesh mesh = wavySheet(30);
    const VertexColours colours = rainbow(mesh.vertexCount());
    // Normals sit between the coordinates and the colours: the reader must skip them exactly.
    const Vertices normals = mesh.vertices.rowwise().normalized();
    MeshWriteOptions options;
    options.binary = binary;
    options.bigEndian = bigEndian;
    options.colours = &colours;
    options.normals = &normals;
    options.unit = std::string("mm"); // not = "mm": GCC 12 warns falsely (-Wmaybe-uninitialized)
    const std::string bytes = encode(mesh, options);
    QVERIFY(bytes.starts_with("ply\nformat "));
    QVERIFY(bytes.find("\ncomment units: mm\n") != std::string::npos);
    QVERIFY(bytes.find("property double z\nproperty double nx\nproperty double ny\n"
                       "property double nz\nproperty uchar red\n") != std::string::npos);
    QVERIFY(bytes.find(!binary     ? "ascii"
                       : bigEndian ? "binary_big_endian"
                                   : "binary_little_endian") != std::string::npos);
    const MeshContents back = readPly(bytes, "sheet.ply");
    QCOMPARE(back.mesh.vertices, mesh.vertices); // bit for bit
    QCOMPARE(back.mesh.faces, mesh.faces);
    QCOMPARE(back.colours, colours);
    QCOMPARE(back.report.polygonsTriangulated, 0);
  }

  void singlePrecisionKeepsFloatAccuracy() {
    const TriangleMesh mesh = wavySheet(20);
    MeshWriteOptions options;
    options.singlePrecision = true;
    for (const bool binary : {true, false}) {
      options.binary = binary;
      const std::string bytes = encode(mesh, options);
      QVERIFY(bytes.find("property float x") != std::string::npos);
      const MeshContents back = readPly(bytes, "sheet.ply");
      QCOMPARE(back.mesh.faces, mesh.faces);
      for (Eigen::Index i = 0; i < mesh.vertices.size(); ++i) {
        const double expected = static_cast<float>(mesh.vertices.data()[i]);
        QCOMPARE(back.mesh.vertices.data()[i], expected);
      }
    }
  }

  void bigEndianEqualsLittleEndian() {
    const MeshContents le = readPlyFile("cube-binary-le.ply");
    const MeshContents be = readPlyFile("cube-binary-be.ply");
    QCOMPARE(le.mesh.vertices, be.mesh.vertices);
    QCOMPARE(le.mesh.faces, be.mesh.faces);
    QCOMPARE(le.colours, be.colours);
  }

  void readsVertexRecordsWithLists() {
    // A list among the vertex properties makes records variable-sized.
    std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                        "property float x\nproperty list uchar short extra\nproperty float y\n"
                        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                        "end_header\n";
    const auto put = [&](const auto value) {
      bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
    };
    const float xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (int v = 0; v < 3; ++v) {
      put(xyz[v][0]);
      put(std::uint8_t(v)); // v shorts follow
      for (int k = 0; k < v; ++k)
        put(std::int16_t(-1));
      put(xyz[v][1]);
      put(xyz[v][2]);
    }
    put(std::uint8_t(3));
    for (const int i : {0, 1, 2})
      put(std::int32_t(i));
    const MeshContents c = readPly(bytes, "lists.ply");
    QCOMPARE(c.mesh.vertexCount(), 3);
    QCOMPARE(c.mesh.vertices(1, 0), 1.0);
    QCOMPARE(c.mesh.vertices(2, 1), 1.0);
    QCOMPARE(c.mesh.faces.row(0), (Eigen::RowVector3i(0, 1, 2)));
  }

  void refusesAbsurdCountsBeforeAllocating() {
    MeshReadOptions small;
    small.limits.maxVertices = 4;
    expectInputError([&] { readPlyFile("cube-ascii.ply", small); }, "cube-ascii.ply",
                     "too large: 8 vertices, limit 4", 4);
    small = {};
    small.limits.maxFaces = 5;
    expectInputError([&] { readPlyFile("cube-binary-le.ply", small); }, "cube-binary-le.ply",
                     "too large: 6 faces, limit 5", 13);
  }

  void reportsEachMalformedFile_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("reason");
    QTest::addColumn<int>("line"); // -1: binary data, no line
    QTest::newRow("empty") << "empty.ply"
                           << "empty file" << -1;
    QTest::newRow("not a PLY file") << "not-ply.ply"
                                    << "not a PLY file" << 1;
    QTest::newRow("binary noise") << "binary-noise.ply"
                                  << "unknown header line" << 2;
    QTest::newRow("unknown type") << "unknown-type.ply"
                                  << "unknown property type 'quad'" << 6;
    QTest::newRow("no end_header") << "no-end-header.ply"
                                   << "no 'end_header'" << 4;
    QTest::newRow("no faces") << "no-face-element.ply"
                              << "no face element" << -1;
    QTest::newRow("10^12 vertices") << "huge-count.ply"
                                    << "too large: 1000000000000 vertices, limit 5000000" << 3;
    QTest::newRow("truncated binary") << "truncated-binary.ply"
                                      << "truncated: the file ends inside face 4 of 6" << -1;
    QTest::newRow("index out of range")
        << "index-out-of-range.ply"
        << "face refers to vertex 3, but there are only 3 vertices" << 13;
    QTest::newRow("NaN, ascii") << "nan-vertex.ply"
                                << "NaN or infinite coordinate" << 11;
    QTest::newRow("Inf, binary") << "inf-vertex-binary.ply"
                                 << "vertex 2 has a NaN or infinite coordinate" << -1;
    QTest::newRow("two-vertex face") << "two-vertex-face.ply"
                                     << "face has 2 vertices; a face needs at least three" << 13;
  }
  void reportsEachMalformedFile() {
    QFETCH(QString, file);
    QFETCH(QString, reason);
    QFETCH(int, line);
    expectInputError([&] { readPlyFile(file); }, file, reason, line);
  }

  void refusesEveryTruncationOfABinaryFile() {
    const std::string whole = readFileBytes(meshData("cube-binary-le.ply"), 1 << 20);
    const std::size_t header = whole.find("end_header\n") + 11;
    for (std::size_t size = header; size < whole.size(); ++size) {
      bool refused = false;
      try {
        readPly(std::string_view(whole).substr(0, size), "cut.ply");
      } catch (const InputError& e) {
        refused = QString(e.what()).contains("truncated");
      }
      QVERIFY2(refused, qPrintable(QString("accepted the first %1 bytes").arg(size)));
    }
  }

  // Headers that do not fit their data, named by their cause (tests/data/hostile).
  void namesTheCauseWhenTheHeaderDoesNotFitTheData_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("reason");
    QTest::addColumn<int>("line");
    QTest::newRow("version 2.0") << "ply-version-2.ply"
                                 << "PLY version '2.0' is not supported; Mensura reads version 1.0"
                                 << 2;
    QTest::newRow("property twice") << "ply-duplicate-property.ply"
                                    << "property 'x' is declared twice in element 'vertex'" << 7;
    QTest::newRow("vertex count low, ascii")
        << "ply-vertex-count-low-ascii.ply"
        << "the header announces 4 vertices (line 3), but 8 lines of vertex data follow it" << 3;
    QTest::newRow("vertex count low, binary")
        << "ply-vertex-count-low-binary.ply"
        << "the header announces 4 vertices (line 3), but the data's 252 bytes hold 8 vertices "
           "and 12 triangles"
        << -1;
    QTest::newRow("byte order") << "ply-wrong-byte-order.ply"
                                << "the data is in the other byte order than the header's "
                                   "'format binary_little_endian' says"
                                << -1;
  }
  void namesTheCauseWhenTheHeaderDoesNotFitTheData() {
    QFETCH(QString, file);
    QFETCH(QString, reason);
    QFETCH(int, line);
    expectInputError([&] { readPlyFile("../hostile/mesh/" + file); }, file, reason, line);
  }

  // Data past the last element: a face count lower than the data would drop faces.
  void refusesMoreDataThanTheHeaderAnnounces() {
    const std::string ascii = readFileBytes(meshData("cube-ascii.ply"), 1 << 20) + "1 2\n";
    expectInputError([&] { readPly(ascii, "more.ply"); }, "more.ply",
                     "more data follows the last element: the header's counts (8 vertices, 6 "
                     "faces) are lower than the data's",
                     37);
    TriangleMesh cube = test::unitCube();
    std::string binary = encode(cube, {});
    binary += std::string("\x03\0\0\0\0\x01\0\0\0\x02\0\0\0", 13); // one face more
    expectInputError([&] { readPly(binary, "more.ply"); }, "more.ply",
                     "13 bytes follow the last element", -1);
    QCOMPARE(readPly(encode(cube, {}) + "\n", "newline.ply").report.warnings.size(),
             std::size_t{1}); // less than a record: a warning only
  }
};

QTEST_APPLESS_MAIN(PlyFileTest)
#include "PlyFileTest.moc"
