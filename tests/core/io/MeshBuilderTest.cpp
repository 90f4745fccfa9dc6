// MeshBuilder, the back half of every reader: fans polygons from their first corner, keeps each
// triangle's source polygon and group, reports what it repaired or found, and turns each
// defect into an InputError naming the file and the line (text) or the element (binary), with
// vertex numbers as the file writes them.
#include "core/io/MeshBuilder.h"

#include "core/common/InputError.h"

#include <QtTest>

#include <functional>
#include <limits>

using namespace mensura;

namespace {
// A unit square (vertices 0-3) and a point 4 above it.
void addPyramidVertices(MeshBuilder& b) {
  b.addVertex(0, 0, 0, 1);
  b.addVertex(1, 0, 0, 2);
  b.addVertex(1, 1, 0, 3);
  b.addVertex(0, 1, 0, 4);
  b.addVertex(0.5, 0.5, 1, 5);
}

// The InputError `build` throws, or a failure when it throws none.
InputError errorOf(const std::function<void()>& build) {
  try {
    build();
  } catch (const InputError& e) {
    return e;
  }
  return InputError("", "no error");
}
} // namespace

class MeshBuilderTest : public QObject {
  Q_OBJECT
private slots:
  void fansPolygonsAndKeepsTheirSource() {
    MeshBuilder b("pyramid.obj", {}, true, 1);
    addPyramidVertices(b);
    const int base[] = {0, 3, 2, 1};
    b.addPolygon(base, 4, 10, 0);
    for (int k = 0; k < 4; ++k) b.addTriangle(k, (k + 1) % 4, 4, 11 + k, 1);
    const MeshContents c = b.finish();
    QCOMPARE(c.mesh.faceCount(), 6);
    QCOMPARE(c.mesh.faces.row(0), Eigen::RowVector3i(0, 3, 2)); // the fan from corner 0
    QCOMPARE(c.mesh.faces.row(1), Eigen::RowVector3i(0, 2, 1));
    QCOMPARE(c.sourcePolygon, (std::vector<int>{0, 0, 1, 2, 3, 4}));
    QCOMPARE(c.triangleGroups, (std::vector<int>{0, 0, 1, 1, 1, 1}));
    QCOMPARE(c.report.polygonsTriangulated, 1);
    QCOMPARE(c.report.boundaryEdges, 0L); // closed
    QVERIFY(c.report.warnings.empty());
  }

  void defectsNameTheFileAndTheLine() {
    const auto text = [](const std::function<void(MeshBuilder&)>& add) {
      return errorOf([&] {
        MeshBuilder b("m.obj", {}, true, 1);
        addPyramidVertices(b);
        add(b);
        b.finish();
      });
    };
    InputError e = text([](MeshBuilder& b) { b.addTriangle(0, 1, 9, 7); });
    QCOMPARE(e.source(), std::string("m.obj"));
    QCOMPARE(e.line(), std::optional<long>(7));
    QCOMPARE(e.reason(), std::string("face refers to vertex 10, but there are only 5 vertices"));
    e = text([](MeshBuilder& b) { b.addTriangle(0, 2, 2, 8); });
    QCOMPARE(e.reason(), std::string("face is degenerate: it uses vertex 3 more than once"));
    e = text([](MeshBuilder& b) {
      b.addTriangle(0, 1, 4, 8);
      b.addTriangle(1, 4, 0, 9);
    });
    QCOMPARE(e.line(), std::optional<long>(9));
    QCOMPARE(e.reason(), std::string("face duplicates the face on line 8 (same three vertices)"));
    e = text([](MeshBuilder& b) {
      const int two[] = {0, 1};
      b.addPolygon(two, 2, 12);
    });
    QCOMPARE(e.reason(), std::string("face has 2 vertices; a face needs at least three"));
    e = errorOf([] {
      MeshBuilder b("m.obj", {}, true, 1);
      b.addVertex(0, std::numeric_limits<double>::quiet_NaN(), 0, 3);
    });
    QCOMPARE(e.line(), std::optional<long>(3));
    QCOMPARE(e.reason(), std::string("vertex has a NaN or infinite coordinate"));
  }

  void binaryPlacesAreElementIndices() {
    const InputError e = errorOf([] {
      MeshBuilder b("m.ply", {}, false);
      addPyramidVertices(b);
      b.addTriangle(0, 1, 4, 0);
      b.addTriangle(0, 1, 7, 1);
      b.finish();
    });
    QCOMPARE(e.line(), std::nullopt);
    QCOMPARE(e.reason(), std::string("face 1 refers to vertex 7, but there are only 5 vertices"));
  }

  void emptyInputsAreNotMeshes() {
    QCOMPARE(errorOf([] { MeshBuilder("e.ply", {}, false).finish(); }).reason(),
             std::string("no vertices: not a mesh"));
    QCOMPARE(errorOf([] {
               MeshBuilder b("p.ply", {}, false);
               addPyramidVertices(b);
               b.finish();
             }).reason(),
             std::string("no faces: a point cloud, not a surface mesh"));
  }

  void reportsWhatItFound() {
    // A single triangle and two vertices it does not use: open, with unused vertices.
    MeshBuilder b("t.ply", {}, false);
    addPyramidVertices(b);
    b.addTriangle(0, 1, 2, 0);
    const MeshContents c = b.finish();
    QCOMPARE(c.report.boundaryEdges, 3L);
    QCOMPARE(c.report.unusedVertices, 2);
    QCOMPARE(c.report.warnings.back(), std::string("2 vertex(es) not used by any face"));
    // Colours must match the vertices.
    MeshBuilder d("t.ply", {}, false);
    addPyramidVertices(d);
    d.addTriangle(0, 1, 2, 0);
    QCOMPARE(errorOf([&] { d.finish(VertexColours(3, 3)); }).reason(),
             std::string("colours given for 3 of 5 vertices"));
  }
};

QTEST_APPLESS_MAIN(MeshBuilderTest)
#include "MeshBuilderTest.moc"
