// extractGroup: the triangles of one OBJ face group with only the vertices they use, in their
// original order, and the maps back; an unknown group is refused by name. unitComments: the
// lines that say a mesh's unit and up axis.
#include "core/io/MeshContents.h"

#include <QtTest>

using namespace mensura;

namespace {
// Two triangles of group "head" and one of "body", over six vertices; vertex 5 is unused.
MeshContents twoGroups() {
  MeshContents c;
  c.mesh.vertices.resize(6, 3);
  for (int v = 0; v < 6; ++v) c.mesh.vertices.row(v) << v, 10.0 * v, 100.0 * v;
  c.mesh.faces.resize(3, 3);
  c.mesh.faces << 0, 1, 2, //
      3, 1, 4,             //
      2, 4, 3;
  c.groupNames = {"body", "head"};
  c.triangleGroups = {1, 0, 1};
  return c;
}
} // namespace

class MeshContentsTest : public QObject {
  Q_OBJECT
private slots:
  void extractsOneGroupWithItsVertices() {
    std::vector<int> vertexMap, triangleMap;
    const TriangleMesh head = extractGroup(twoGroups(), "head", &vertexMap, &triangleMap);
    // Triangles 0 and 2 use vertices 0, 1, 2, 3, 4, renumbered in their original order.
    QCOMPARE(vertexMap, (std::vector<int>{0, 1, 2, 3, 4}));
    QCOMPARE(triangleMap, (std::vector<int>{0, 2}));
    QCOMPARE(head.faceCount(), 2);
    QCOMPARE(head.faces.row(1), Eigen::RowVector3i(2, 4, 3));
    const TriangleMesh body = extractGroup(twoGroups(), "body", &vertexMap);
    QCOMPARE(vertexMap, (std::vector<int>{1, 3, 4}));
    QCOMPARE(body.faces.row(0), Eigen::RowVector3i(1, 0, 2)); // 3, 1, 4 renumbered
    QCOMPARE(body.vertices.row(2), Eigen::RowVector3d(4, 40, 400));
  }

  void anUnknownGroupIsRefusedByName() {
    try {
      extractGroup(twoGroups(), "feet");
      QFAIL("no error");
    } catch (const std::invalid_argument& e) {
      QCOMPARE(std::string(e.what()), std::string("the mesh has no face group 'feet'"));
    }
  }

  void unitCommentsSayWhatIsSet() {
    MeshWriteOptions o;
    QVERIFY(unitComments(o).empty());
    o.unit = "mm";
    QCOMPARE(unitComments(o), (std::vector<std::string>{"units: mm"}));
    o.up = "+z";
    QCOMPARE(unitComments(o), (std::vector<std::string>{"units: mm", "up: +z"}));
  }
};

QTEST_APPLESS_MAIN(MeshContentsTest)
#include "MeshContentsTest.moc"
