#include "core/io/StlFile.h"

#include "MeshTestSupport.h"
#include "core/io/FileBytes.h"

#include <QtTest>

#include <cstring>

using namespace mensura;
using mensura::test::expectInputError;
using mensura::test::meshData;

namespace {
MeshContents readStlFile(const QString& name) {
  const std::string path = meshData(name);
  return readStl(readFileBytes(path, 1 << 20), path);
}

// Binary STL of the given triangles (corner coordinates, 9 per triangle).
std::string binaryStl(const std::vector<float>& corners) {
  std::string bytes(80, ' ');
  const auto put = [&](auto value) {
    bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  put(std::uint32_t(corners.size() / 9));
  for (std::size_t t = 0; t < corners.size() / 9; ++t) {
    for (int k = 0; k < 3; ++k)
      put(0.0f);
    for (int k = 0; k < 9; ++k)
      put(corners[9 * t + std::size_t(k)]);
    put(std::uint16_t(0));
  }
  return bytes;
}
} // namespace

class StlFileTest : public QObject {
  Q_OBJECT
private slots:
  void weldsTheCubesCorners_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("ascii") << "cube-ascii.stl";
    QTest::newRow("binary, header starting with 'solid'") << "cube-binary.stl";
  }
  void weldsTheCubesCorners() {
    QFETCH(QString, file);
    const MeshContents c = readStlFile(file);
    // 36 corners welded into the cube's 8 vertices, numbered by first appearance.
    QCOMPARE(c.mesh.vertexCount(), 8);
    QCOMPARE(c.mesh.faceCount(), 12);
    QCOMPARE(c.report.boundaryEdges, 0L); // welded, so closed
    QCOMPARE(c.report.inconsistentEdges, 0L);
    QVERIFY(c.report.nonManifoldEdges.empty());
    const TriangleMesh cube = test::unitCube();
    for (int t = 0; t < 12; ++t)
      for (int k = 0; k < 3; ++k)
        QCOMPARE(c.mesh.vertices.row(c.mesh.faces(t, k)), cube.vertices.row(cube.faces(t, k)));
    // First appearance order: the first triangle is cube corners 0, 3, 2.
    QCOMPARE(c.mesh.faces.row(0), (Eigen::RowVector3i(0, 1, 2)));
  }

  void writesBinaryThatReadsBack() {
    TriangleMesh cube = test::unitCube();
    cube.vertices *= 0.1; // not exact in float
    MeshWriteOptions options;
    options.unit = std::string("cm"); // not = "cm": GCC 12 warns falsely (-Wmaybe-uninitialized)
    options.up = std::string("+z");
    const std::string bytes = encodeStl(cube, options);
    QCOMPARE(bytes.size(), std::size_t(84 + 50 * 12));
    QVERIFY(bytes.starts_with("Mensura " MENSURA_VERSION " binary STL; units: cm; up: +z"));
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    QCOMPARE(count, 12u);
    // The first facet's normal: the cube's bottom face (corners 0, 3, 2) faces -Z.
    float normal[3];
    std::memcpy(normal, bytes.data() + 84, 12);
    QCOMPARE(normal[0], 0.0f);
    QCOMPARE(normal[1], 0.0f);
    QCOMPARE(normal[2], -1.0f);
    const MeshContents back = readStl(bytes, "cube.stl");
    QCOMPARE(back.mesh.vertexCount(), 8); // welded again
    QCOMPARE(back.mesh.faceCount(), 12);
    QCOMPARE(back.report.boundaryEdges, 0L);
    for (Eigen::Index i = 0; i < back.mesh.vertices.size(); ++i) {
      const double v = back.mesh.vertices.data()[i];
      QVERIFY(v == double(0.0f) || v == double(float(0.1)));
    }
  }

  void asciiEqualsBinary() {
    const MeshContents ascii = readStlFile("cube-ascii.stl");
    const MeshContents binary = readStlFile("cube-binary.stl");
    QCOMPARE(ascii.mesh.vertices, binary.mesh.vertices);
    QCOMPARE(ascii.mesh.faces, binary.mesh.faces);
  }

  void weldsNegativeZeroWithZeroButNotNearlyEqualCorners() {
    const std::vector<float> corners = {0,     0, 0, 1,     0, 0, 0, 1, 0, //
                                        -0.0f, 0, 0, 0,     0, 1, 1, 0, 0, //
                                        1,     0, 0, 1e-7f, 1, 0, 0, 1, 0};
    const MeshContents c = readStl(binaryStl(corners), "weld.stl");
    // (0,0,0) and (-0,0,0) are one vertex; (1e-7,1,0) is not (0,1,0).
    QCOMPARE(c.mesh.vertexCount(), 5);
    QCOMPARE(c.mesh.faces.row(1), (Eigen::RowVector3i(0, 3, 1)));
    QCOMPARE(c.mesh.faces.row(2), (Eigen::RowVector3i(1, 4, 2)));
  }

  void acceptsUppercaseKeywordsAndCrlf() {
    const MeshContents c =
        readStl("SOLID x\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\n"
                "VERTEX 1 0 0\r\nVERTEX 0 1 0\r\nENDLOOP\r\nENDFACET\r\nENDSOLID x\r\n",
                "upper.stl");
    QCOMPARE(c.mesh.faceCount(), 1);
  }

  void reportsEachMalformedFile_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("reason");
    QTest::addColumn<int>("line");
    QTest::newRow("empty") << "empty.stl"
                           << "empty file" << -1;
    QTest::newRow("truncated binary") << "truncated-binary.stl"
                                      << "truncated: the header announces 12 triangles" << -1;
    QTest::newRow("truncated ascii") << "truncated-ascii.stl"
                                     << "expected the z coordinate" << 13;
    QTest::newRow("NaN, binary") << "nan-binary.stl"
                                 << "triangle 0 has a NaN or infinite" << -1;
  }
  void reportsEachMalformedFile() {
    QFETCH(QString, file);
    QFETCH(QString, reason);
    QFETCH(int, line);
    expectInputError([&] { readStlFile(file); }, file, reason, line);
  }

  void reportsDegenerateFacetsAfterWelding() {
    const std::vector<float> corners = {0, 0, 0, 1, 0, 0, 0, 1, 0, //
                                        0, 0, 0, 1, 0, 0, 0, 0, 0};
    expectInputError([&] { readStl(binaryStl(corners), "sliver.stl"); }, "sliver.stl",
                     "face 1 is degenerate", -1);
  }

  void refusesAHugeTriangleCountBeforeAllocating() {
    std::string bytes(84, '\0');
    const std::uint32_t count = 4'000'000'000u;
    std::memcpy(bytes.data() + 80, &count, 4);
    expectInputError([&] { readStl(bytes, "huge.stl"); }, "huge.stl",
                     "too large: 4000000000 faces, limit", -1);
  }

  // A count lower than the data, and text STL does not define (tests/data/hostile).
  void refusesWhatTheFileDoesNotSay() {
    expectInputError([] { readStlFile("../hostile/mesh/stl-binary-count-low.stl"); },
                     "stl-binary-count-low.stl",
                     "the header announces 11 triangles (634 bytes), but the file has 684 bytes, "
                     "room for 12 triangles",
                     -1);
    expectInputError([] { readStlFile("../hostile/mesh/stl-ascii-garbage-keywords.stl"); },
                     "stl-ascii-garbage-keywords.stl",
                     "expected 'outer loop', found 'outer banana'", 3);
    const std::string facet = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                              "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n";
    QCOMPARE(readStl(facet, "ok.stl").mesh.faceCount(), 1);
    const auto refused = [&](const std::string& from, const std::string& to, const QString& why,
                             long line) {
      std::string text = facet;
      text.replace(text.find(from), from.size(), to);
      expectInputError([&] { readStl(text, "bad.stl"); }, "bad.stl", why, line);
    };
    refused("vertex 1 0 0", "vertex 1 0 0 7", "unexpected '7' after 'vertex'", 5);
    refused("endfacet", "endfacet now", "unexpected 'now' after 'endfacet'", 8);
    refused("facet normal 0 0 1", "facet normal 0 0", "expected 'facet normal NX NY NZ'", 2);
    refused("facet normal 0 0 1", "facet nomral 0 0 1", "expected 'facet normal NX NY NZ'", 2);
  }
};

QTEST_APPLESS_MAIN(StlFileTest)
#include "StlFileTest.moc"
