#include "core/mesh/MeshValidation.h"

#include "core/common/InputError.h"

#include <QtTest>

#include <limits>

using namespace mensura;

namespace {

// A closed, consistently oriented tetrahedron.
TriangleMesh tetrahedron() {
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.faces.resize(4, 3);
  mesh.faces << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return mesh;
}

TriangleMesh withFaces(TriangleMesh mesh, std::initializer_list<std::array<int, 3>> faces) {
  mesh.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  Eigen::Index row = 0;
  for (const auto& face : faces) {
    mesh.faces.row(row++) << face[0], face[1], face[2];
  }
  return mesh;
}

} // namespace

class MeshValidationTest : public QObject {
  Q_OBJECT
private slots:
  void aTetrahedronIsClosedAndConsistent() {
    const TriangleMesh mesh = tetrahedron();
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces);
    QVERIFY(v.valid());
    QVERIFY(v.manifold());
    QVERIFY(v.closed());
    QVERIFY(v.consistentlyOriented());
    QCOMPARE(v.boundaryEdges, 0L);
  }

  void anOpenTriangleHasThreeBoundaryEdges() {
    const TriangleMesh mesh = withFaces(tetrahedron(), {{0, 1, 2}});
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces);
    QVERIFY(v.manifold());
    QVERIFY(!v.closed());
    QCOMPARE(v.boundaryEdges, 3L);
  }

  void findsNonFiniteVertices() {
    TriangleMesh mesh = tetrahedron();
    mesh.vertices(2, 1) = std::numeric_limits<double>::quiet_NaN();
    mesh.vertices(3, 0) = std::numeric_limits<double>::infinity();
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces);
    QCOMPARE(v.defects.size(), std::size_t{2});
    QCOMPARE(v.defects[0].kind, MeshDefect::Kind::NonFiniteVertex);
    QCOMPARE(v.defects[0].element, 2);
    QCOMPARE(v.defects[1].element, 3);
    QCOMPARE(QString::fromStdString(v.defects[0].describe(4)),
             QString("vertex 2 has a NaN or infinite coordinate"));
  }

  void findsIndicesOutOfRange() {
    const TriangleMesh mesh = withFaces(tetrahedron(), {{0, 1, 2}, {0, 1, 4}, {-1, 1, 2}});
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces);
    QCOMPARE(v.defects.size(), std::size_t{2});
    QCOMPARE(v.defects[0].kind, MeshDefect::Kind::IndexOutOfRange);
    QCOMPARE(v.defects[0].element, 1);
    QCOMPARE(v.defects[0].other, 4);
    QCOMPARE(v.defects[1].other, -1);
    QCOMPARE(QString::fromStdString(v.defects[0].describe(4)),
             QString("face 1 refers to vertex 4, but there are 4 vertices"));
  }

  void findsRepeatedVertices() {
    const TriangleMesh mesh = withFaces(tetrahedron(), {{0, 1, 2}, {3, 1, 3}});
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces);
    QCOMPARE(v.defects.size(), std::size_t{1});
    QCOMPARE(v.defects[0].kind, MeshDefect::Kind::RepeatedVertex);
    QCOMPARE(v.defects[0].element, 1);
    QCOMPARE(v.defects[0].other, 3);
  }

  void findsDuplicatesInEitherOrientation() {
    const TriangleMesh mesh = withFaces(
        tetrahedron(), {{0, 2, 1}, {0, 1, 3}, {1, 2, 0}, {3, 2, 0}, {1, 0, 2}, {0, 3, 2}});
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces);
    // Faces 2 and 4 repeat face 0 (rotated, and reversed); face 5 repeats face 3.
    QCOMPARE(v.defects.size(), std::size_t{3});
    for (const MeshDefect& d : v.defects)
      QCOMPARE(d.kind, MeshDefect::Kind::DuplicateFace);
    QCOMPARE(v.defects[0].element, 2);
    QCOMPARE(v.defects[0].other, 0);
    QCOMPARE(v.defects[1].element, 4);
    QCOMPARE(v.defects[1].other, 0);
    QCOMPARE(v.defects[2].element, 5);
    QCOMPARE(v.defects[2].other, 3);
  }

  void defectsComeInFaceOrderAndAreCapped() {
    // A duplicate (face 1) before an out-of-range index (face 2): the duplicate is found by a
    // later pass, but must still come first.
    const TriangleMesh mesh =
        withFaces(tetrahedron(), {{0, 1, 2}, {2, 1, 0}, {0, 1, 7}, {0, 9, 1}});
    const MeshValidation all = validateMesh(mesh.vertices, mesh.faces);
    QCOMPARE(all.defects.size(), std::size_t{3});
    QCOMPARE(all.defects[0].kind, MeshDefect::Kind::DuplicateFace);
    QVERIFY(!all.defectsTruncated);
    const MeshValidation first = validateMesh(mesh.vertices, mesh.faces, 1);
    QCOMPARE(first.defects.size(), std::size_t{1});
    QCOMPARE(first.defects[0].element, 1);
    QVERIFY(first.defectsTruncated);
  }

  void withoutTopologyChecksOnlyCoordinatesAndIndices() {
    TriangleMesh mesh = withFaces(tetrahedron(), {{0, 1, 2}, {2, 1, 0}, {0, 1, 5}});
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces, 100, false);
    QCOMPARE(v.defects.size(), std::size_t{1}); // the range error; the duplicate is not looked for
    QCOMPARE(v.defects[0].kind, MeshDefect::Kind::IndexOutOfRange);
    QCOMPARE(v.boundaryEdges, 0L);
  }

  void findsNonManifoldEdges() {
    // Three triangles on the edge (0, 1).
    TriangleMesh mesh;
    mesh.vertices.resize(5, 3);
    mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
    mesh = withFaces(mesh, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces);
    QVERIFY(v.valid());
    QVERIFY(!v.manifold());
    QCOMPARE(v.nonManifoldEdges.size(), std::size_t{1});
    QCOMPARE(v.nonManifoldEdges[0], (std::array<int, 2>{0, 1}));
    QCOMPARE(v.nonManifoldEdgeFaces[0], 2);
    QCOMPARE(v.boundaryEdges, 6L);
  }

  void findsInconsistentOrientation() {
    TriangleMesh mesh = tetrahedron();
    mesh.faces.row(3) << 1, 3, 2; // flipped
    const MeshValidation v = validateMesh(mesh.vertices, mesh.faces);
    QVERIFY(v.closed());
    QVERIFY(!v.consistentlyOriented());
    QCOMPARE(v.inconsistentEdges, 3L);
  }

  void requireValidMeshThrowsWithTheSource() {
    const TriangleMesh broken = withFaces(tetrahedron(), {{0, 1, 9}});
    try {
      requireValidMesh(broken, "subject-007.ply");
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(QString(e.what()),
               QString("subject-007.ply: face 0 refers to vertex 9, but there are 4 vertices"));
    }
    TriangleMesh fan;
    fan.vertices.resize(5, 3);
    fan.vertices.setRandom();
    fan = withFaces(fan, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    QVERIFY(!requireValidMesh(fan, "fan.obj").manifold()); // reported, not refused
    QVERIFY_EXCEPTION_THROWN(requireValidMesh(fan, "fan.obj", true), InputError);
    QVERIFY(requireValidMesh(tetrahedron(), "tet.obj", true).closed());
  }

  void aGridIsOpenManifoldAndConsistent() {
    // 50 x 40 quads split in two: boundary = perimeter edges.
    const int nx = 50, ny = 40;
    TriangleMesh grid;
    grid.vertices.resize((nx + 1) * (ny + 1), 3);
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        grid.vertices.row(j * (nx + 1) + i) << i, j, 0;
    grid.faces.resize(2 * nx * ny, 3);
    int f = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
        grid.faces.row(f++) << a, b, c;
        grid.faces.row(f++) << a, c, d;
      }
    const MeshValidation v = validateMesh(grid.vertices, grid.faces);
    QVERIFY(v.manifold());
    QVERIFY(v.consistentlyOriented());
    QCOMPARE(v.boundaryEdges, long{2 * (nx + ny)});
  }
};

QTEST_APPLESS_MAIN(MeshValidationTest)
#include "MeshValidationTest.moc"
