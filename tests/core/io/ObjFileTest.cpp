#include "core/io/ObjFile.h"

#include "MeshTestSupport.h"
#include "core/io/FileBytes.h"
#include "core/mesh/MeshValidation.h"

#include <QtTest>

#include <filesystem>
#include <numeric>
#include <sstream>

using namespace mensura;
using mensura::test::expectInputError;
using mensura::test::meshData;

namespace {

MeshContents readObjFile(const QString& name, const MeshReadOptions& options = {}) {
  const std::string path = meshData(name);
  return readObj(readFileBytes(path, options.limits.maxFileBytes), path, options);
}

int trianglesInGroup(const MeshContents& c, const std::string& name) {
  const auto found = std::find(c.groupNames.begin(), c.groupNames.end(), name);
  if (found == c.groupNames.end()) return -1;
  const int group = static_cast<int>(found - c.groupNames.begin());
  return static_cast<int>(std::count(c.triangleGroups.begin(), c.triangleGroups.end(), group));
}

} // namespace

class ObjFileTest : public QObject {
  Q_OBJECT
private slots:
  void readsQuadsGroupsAndEveryCornerForm() {
    // v/vt, v//vn, v/vt/vn, negative indices, a tab-indented line, o/s/usemtl/mtllib/vt/vn.
    const MeshContents c = readObjFile("cube-quads.obj");
    const TriangleMesh cube = test::unitCube();
    QCOMPARE(c.mesh.vertices, cube.vertices);
    QCOMPARE(c.mesh.faces, cube.faces);
    QCOMPARE(c.report.polygonsTriangulated, 6);
    QCOMPARE(c.sourcePolygon, (std::vector<int>{0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5}));
    QCOMPARE(c.groupNames, (std::vector<std::string>{"bottom", "top", "sides"}));
    QCOMPARE(c.triangleGroups, (std::vector<int>{0, 0, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2}));
    QCOMPARE(c.report.boundaryEdges, 0L);
    QCOMPARE(c.report.inconsistentEdges, 0L);
    QVERIFY(c.report.warnings.empty());
    QCOMPARE(c.colours.rows(), Eigen::Index{0});
  }

  void crlfEqualsLf() {
    const MeshContents lf = readObjFile("cube-quads.obj");
    const MeshContents crlf = readObjFile("cube-quads-crlf.obj");
    QCOMPARE(crlf.mesh.vertices, lf.mesh.vertices);
    QCOMPARE(crlf.mesh.faces, lf.mesh.faces);
    QCOMPARE(crlf.groupNames, lf.groupNames); // no '\r' left in the names
    QCOMPARE(crlf.triangleGroups, lf.triangleGroups);
  }

  void fansAPolygonFromItsFirstCorner() {
    const MeshContents c = readObjFile("pentagon.obj");
    Faces expected(3, 3);
    expected << 0, 1, 2, 0, 2, 3, 0, 3, 4;
    QCOMPARE(c.mesh.faces, expected);
    QCOMPARE(c.report.polygonsTriangulated, 1);
    QCOMPARE(c.sourcePolygon, (std::vector<int>{0, 0, 0}));
    QCOMPARE(c.groupNames, (std::vector<std::string>{"default"}));
  }

  void readsVertexColours() {
    const MeshContents c = readObjFile("coloured-triangle.obj");
    VertexColours expected(3, 3);
    expected << 255, 0, 0, 0, 255, 0, 0, 0, 255;
    QCOMPARE(c.colours, expected);
  }

  void extractsOneGroup() {
    const MeshContents c = readObjFile("cube-quads.obj");
    std::vector<int> vertexMap, triangleMap;
    const TriangleMesh top = extractGroup(c, "top", &vertexMap, &triangleMap);
    QCOMPARE(vertexMap, (std::vector<int>{4, 5, 6, 7}));
    QCOMPARE(triangleMap, (std::vector<int>{2, 3}));
    Faces expected(2, 3);
    expected << 0, 1, 2, 0, 2, 3;
    QCOMPARE(top.faces, expected);
    QCOMPARE(top.vertices.row(2), c.mesh.vertices.row(6));
    QVERIFY_EXCEPTION_THROWN(extractGroup(c, "lid"), std::invalid_argument);
  }

  void roundTripsExactlyWithColours() {
    TriangleMesh mesh = test::unitCube();
    mesh.vertices *= std::acos(-1.0); // digits that need the shortest exact form
    mesh.vertices(3, 1) = -1e-300;
    mesh.vertices(5, 2) = 123456789.123456789;
    VertexColours colours(8, 3);
    for (int v = 0; v < 8; ++v)
      colours.row(v) << v * 36, 255 - v, (v * 101) % 256;
    std::ostringstream out;
    MeshWriteOptions options;
    options.colours = &colours;
    writeObj(out, mesh, options);
    const MeshContents back = readObj(out.str(), "cube.obj");
    QCOMPARE(back.mesh.vertices, mesh.vertices);
    QCOMPARE(back.mesh.faces, mesh.faces);
    QCOMPARE(back.colours, colours);
    QVERIFY(back.report.warnings.empty());
  }

  void writesNormalsAndTheUnit() {
    const TriangleMesh mesh = test::unitCube();
    Vertices normals(8, 3);
    for (int v = 0; v < 8; ++v)
      normals.row(v) = (mesh.vertices.row(v).array() - 0.5).matrix().normalized();
    MeshWriteOptions options;
    options.normals = &normals;
    options.unit = std::string("cm"); // not = "cm": GCC 12 warns falsely (-Wmaybe-uninitialized)
    options.up = std::string("+z");
    const std::string text = encodeObj(mesh, options);
    QVERIFY(text.find("\n# units: cm\n# up: +z\n") != std::string::npos);
    QVERIFY(text.find("\nf 1//1 4//4 3//3\n") != std::string::npos);
    const MeshContents back = readObj(text, "cube.obj");
    QCOMPARE(back.mesh.vertices, mesh.vertices);
    QCOMPARE(back.mesh.faces, mesh.faces);
    // Each vn line reads back as written (shortest exact form).
    std::istringstream lines(text);
    int v = 0;
    for (std::string line; std::getline(lines, line);) {
      if (!line.starts_with("vn ")) continue;
      std::istringstream in(line.substr(3));
      double x, y, z;
      in >> x >> y >> z;
      QCOMPARE(Eigen::RowVector3d(x, y, z), Eigen::RowVector3d(normals.row(v++)));
    }
    QCOMPARE(v, 8);
  }

  void reportsNonManifoldEdgesOrRefusesThem() {
    const MeshContents c = readObjFile("non-manifold.obj");
    QCOMPARE(c.report.nonManifoldEdges.size(), std::size_t{1});
    QCOMPARE(c.report.nonManifoldEdges[0], (std::array<int, 2>{0, 1}));
    QVERIFY(!c.report.warnings.empty());
    QVERIFY(QString::fromStdString(c.report.warnings[0]).contains("non-manifold"));
    MeshReadOptions strict;
    strict.requireManifold = true;
    expectInputError([&] { readObjFile("non-manifold.obj", strict); }, "non-manifold.obj",
                     "non-manifold", 8);
  }

  void refusesMoreVerticesThanTheLimit() {
    MeshReadOptions small;
    small.limits.maxVertices = 7;
    expectInputError([&] { readObjFile("cube-quads.obj", small); }, "cube-quads.obj",
                     "too large: 8 vertices, limit 7", -1);
  }

  void reportsEachMalformedFile_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("reason");
    QTest::addColumn<int>("line");
    QTest::newRow("empty") << "empty.obj"
                           << "empty file" << -1;
    QTest::newRow("NaN") << "nan-vertex.obj"
                         << "NaN or infinite coordinate" << 2;
    QTest::newRow("Inf") << "inf-vertex.obj"
                         << "NaN or infinite coordinate" << 3;
    QTest::newRow("index out of range")
        << "index-out-of-range.obj"
        << "face refers to vertex 9, but there are only 4 vertices" << 6;
    QTest::newRow("index 0") << "zero-index.obj"
                             << "OBJ indices start at 1" << 5;
    QTest::newRow("relative index before the first vertex")
        << "relative-index-before-first.obj"
        << "relative index -3, but only 2 vertices" << 3;
    QTest::newRow("two-vertex face") << "two-vertex-face.obj"
                                     << "face has 2 vertices; a face needs at least three" << 6;
    QTest::newRow("degenerate face") << "degenerate-face.obj"
                                     << "degenerate: it uses vertex 4 more than once" << 6;
    QTest::newRow("duplicate face") << "duplicate-face.obj"
                                    << "duplicates the face on line 5" << 8;
    QTest::newRow("not a number") << "bad-number.obj"
                                  << "expected a number, found 'abc'" << 5;
    QTest::newRow("unknown statement") << "unknown-statement.obj"
                                       << "unknown statement 'foo'" << 6;
    QTest::newRow("malformed corner") << "malformed-corner.obj"
                                      << "malformed corner '1/2/3/4'" << 5;
    QTest::newRow("no faces") << "no-faces.obj"
                              << "no faces" << -1;
    QTest::newRow("binary noise") << "binary-noise.obj"
                                  << "not a text file" << -1;
  }
  void reportsEachMalformedFile() {
    QFETCH(QString, file);
    QFETCH(QString, reason);
    QFETCH(int, line);
    expectInputError([&] { readObjFile(file); }, file, reason, line);
  }

  // MakeHuman's hm08 base mesh: 19,158 vertices, 18,486 quads in 139 groups; `body` is
  // vertices 0..13379 and faces 0..13377, a closed surface.
  void readsTheMakeHumanBaseMesh() {
    const std::filesystem::path path =
        std::filesystem::path(MENSURA_SHARED_DATA_DIR) / "makehuman" / "base.obj";
    if (!std::filesystem::exists(path))
      QSKIP(qPrintable("MakeHuman data not found at " + QString::fromStdString(path.string())));
    const std::string bytes = readFileBytes(path, defaultLimits.maxFileBytes);
    const MeshContents c = readObj(bytes, path.string());
    QCOMPARE(c.mesh.vertexCount(), 19158);
    QCOMPARE(c.mesh.faceCount(), 2 * 18486);
    QCOMPARE(c.report.polygonsTriangulated, 18486);
    QCOMPARE(c.groupNames.size(), std::size_t{139});
    QCOMPARE(c.groupNames.front(), std::string("body"));
    QCOMPARE(trianglesInGroup(c, "body"), 2 * 13378);
    QVERIFY(c.report.nonManifoldEdges.empty());
    // Triangles 2i and 2i+1 come from quad i, in file order.
    for (int t = 0; t < c.mesh.faceCount(); ++t)
      QCOMPARE(c.sourcePolygon[std::size_t(t)], t / 2);
    // The file's first face is `f 4849/1 1/2 2/3 4848/4`.
    QCOMPARE(c.mesh.faces.row(0), (Eigen::RowVector3i(4848, 0, 1)));
    QCOMPARE(c.mesh.faces.row(1), (Eigen::RowVector3i(4848, 1, 4847)));
    QCOMPARE(c.mesh.vertices(0, 0), -0.3492);
    QCOMPARE(c.mesh.vertices(0, 1), 7.3299);

    std::vector<int> vertexMap, triangleMap;
    const TriangleMesh body = extractGroup(c, "body", &vertexMap, &triangleMap);
    QCOMPARE(body.vertexCount(), 13380);
    QCOMPARE(body.faceCount(), 2 * 13378);
    std::vector<int> firstVertices(13380), firstTriangles(2 * 13378);
    std::iota(firstVertices.begin(), firstVertices.end(), 0);
    std::iota(firstTriangles.begin(), firstTriangles.end(), 0);
    QCOMPARE(vertexMap, firstVertices);
    QCOMPARE(triangleMap, firstTriangles);
    const MeshValidation v = validateMesh(body.vertices, body.faces);
    QVERIFY(v.closed());
    QVERIFY(v.consistentlyOriented());
  }

  // Classic Mac OS line endings would read as one line; the reason is said instead.
  void refusesLinesEndedByACarriageReturnAlone() {
    expectInputError([] { readObjFile("../hostile/mesh/obj-cr-only.obj"); }, "obj-cr-only.obj",
                     "ends its lines with a carriage return alone (classic Mac OS)", -1);
    QCOMPARE(readObj("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n", "crlf.obj").mesh.faceCount(),
             1);
  }
};

QTEST_APPLESS_MAIN(ObjFileTest)
#include "ObjFileTest.moc"
