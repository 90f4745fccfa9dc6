#include "core/io/OffFile.h"

#include "MeshTestSupport.h"
#include "core/io/FileBytes.h"

#include <QtTest>

using namespace mensura;
using mensura::test::expectInputError;
using mensura::test::meshData;

namespace {
MeshContents readOffFile(const QString& name, const MeshReadOptions& options = {}) {
  const std::string path = meshData(name);
  return readOff(readFileBytes(path, options.limits.maxFileBytes), path, options);
}
} // namespace

class OffFileTest : public QObject {
  Q_OBJECT
private slots:
  void readsTheCube() {
    const MeshContents c = readOffFile("cube.off");
    const TriangleMesh cube = test::unitCube();
    QCOMPARE(c.mesh.vertices, cube.vertices);
    QCOMPARE(c.mesh.faces, cube.faces);
    QCOMPARE(c.report.polygonsTriangulated, 6);
    QCOMPARE(c.report.boundaryEdges, 0L);
  }

  void crlfEqualsLf() {
    const MeshContents lf = readOffFile("cube.off");
    const MeshContents crlf = readOffFile("cube-crlf.off");
    QCOMPARE(crlf.mesh.vertices, lf.mesh.vertices);
    QCOMPARE(crlf.mesh.faces, lf.mesh.faces);
  }

  void readsCoffColoursAndCountsOnTheKeywordLine() {
    const MeshContents c = readOffFile("coloured-triangle.off");
    QCOMPARE(c.mesh.faceCount(), 1);
    VertexColours expected(3, 3);
    expected << 255, 0, 0, 0, 255, 0, 0, 0, 255;
    QCOMPARE(c.colours, expected);
  }

  void readsNormalsAndComments() {
    const MeshContents c = readOff("NOFF # with normals\n3 1 0\n0 0 0  0 0 1\n\n# a comment\n"
                                   "1 0 0  0 0 1\n0 1 0 0 0 1 # trailing\n3 0 1 2\n",
                                   "n.off");
    QCOMPARE(c.mesh.vertexCount(), 3);
    QCOMPARE(c.mesh.vertices(2, 1), 1.0);
    QCOMPARE(c.mesh.faces.row(0), (Eigen::RowVector3i(0, 1, 2)));
  }

  void reportsEachMalformedFile_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("reason");
    QTest::addColumn<int>("line");
    QTest::newRow("empty") << "empty.off"
                           << "empty file" << -1;
    QTest::newRow("not OFF") << "not-off.off"
                             << "not an OFF file" << 1;
    QTest::newRow("truncated") << "truncated.off"
                               << "truncated" << 2;
    QTest::newRow("huge counts") << "huge-count.off"
                                 << "too large: 900000000000 vertices, limit" << -1;
    QTest::newRow("index out of range")
        << "index-out-of-range.off"
        << "face refers to vertex 5, but there are only 3 vertices" << 6;
  }
  void reportsEachMalformedFile() {
    QFETCH(QString, file);
    QFETCH(QString, reason);
    QFETCH(int, line);
    expectInputError([&] { readOffFile(file); }, file, reason, line);
  }

  void refusesBinaryAndFourDimensionalVariants() {
    expectInputError([] { readOff(std::string("OFF BINARY\n\0\0\0\3", 15), "b.off"); }, "b.off",
                     "not a text file", -1);
    expectInputError([] { readOff("4OFF\n1 0 0\n0 0 0 0\n", "4d.off"); }, "4d.off", "only 3D OFF",
                     1);
  }

  // Geomview's OFF makes the keyword optional; a count past 64 bits is too large, not a typo.
  void readsAFileWithoutKeywordAndRefusesHugeCounts() {
    const MeshContents c = readOffFile("../hostile/mesh/off-no-keyword.off");
    QCOMPARE(c.mesh.vertexCount(), 8);
    QCOMPARE(c.mesh.faceCount(), 12);
    expectInputError([] { readOffFile("../hostile/mesh/off-huge-count.off"); },
                     "off-huge-count.off",
                     "too large: 99999999999999999999999 faces, limit 10000000", 2);
    expectInputError([] { readOff("8 x 0\n", "bad.off"); }, "bad.off",
                     "expected the face count, found 'x'", 1);
  }
};

QTEST_APPLESS_MAIN(OffFileTest)
#include "OffFileTest.moc"
