// Renders real pictures offscreen (runs under xvfb-run): the body fills the frame, colour maps
// show their colours, overlays are pickable where they are drawn.
#include "render/BodyScene.h"

#include "core/mesh/AnalyticShapes.h"
#include "render/Snapshot.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <QtTest>
#include <limits>

using namespace mensura;
using namespace mensura::render;

namespace {
constexpr int segments = 40, rings = 21;
TriangleMesh body() {
  return cappedCylinder(150.0, 1700.0, segments, rings);
}

int distance(const Rgb& a, const Rgb& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

// Rows of the image that differ from the background colour at the left edge.
std::pair<int, int> coveredRows(const Image& image) {
  int first = -1, last = -1;
  for (int y = 0; y < image.height; ++y) {
    const Rgb background = image.pixel(0, y);
    for (int x = 0; x < image.width; ++x) {
      if (distance(image.pixel(x, y), background) > 30) {
        if (first < 0) first = y;
        last = y;
        break;
      }
    }
  }
  return {first, last};
}

Linearisation ringLoop(int ring) {
  Linearisation l;
  for (int j = 0; j < segments; ++j)
    l.segments.push_back(
        {{ring * segments + j, ring * segments + j, 0.0},
         {ring * segments + (j + 1) % segments, ring * segments + (j + 1) % segments, 0.0}});
  return l;
}
} // namespace

class BodySceneTest : public QObject {
  Q_OBJECT
private slots:
  void bodyFillsTheFrontView() {
    BodyScene scene;
    const TriangleMesh mesh = body();
    scene.setMesh(mesh.vertices, mesh.faces);
    scene.setView(View::Front, 200.0 / 400.0);
    const Image image = renderImage(scene, 200, 400);
    QCOMPARE(image.width, 200);
    QCOMPARE(image.height, 400);
    const auto [first, last] = coveredRows(image);
    QVERIFY2(first >= 0, "the body is not in the picture");
    QVERIFY2(last - first > 0.8 * 400, qPrintable(QString("rows %1..%2").arg(first).arg(last)));
    // The body is lit skin, not background grey.
    const Rgb centre = image.pixel(100, 200);
    QVERIFY2(centre[0] > centre[2] + 20, "the centre pixel is not skin coloured");
  }
  void colourMapShowsBothEnds() {
    BodyScene scene;
    const TriangleMesh mesh = body();
    scene.setMesh(mesh.vertices, mesh.faces);
    Eigen::VectorXd lateral = mesh.vertices.col(0); // -150 .. 150 across the front view
    lateral[0] = std::numeric_limits<double>::quiet_NaN();
    const double range = scene.setColourMap(lateral, "Test", LengthUnit::Millimetre);
    QCOMPARE(scene.nonFiniteColourValues(), 1);
    QVERIFY(range >= 150.0 && range <= 200.0); // rounded up to a nice number
    scene.setView(View::Front, 300.0 / 400.0);
    const Image image = renderImage(scene, 300, 400);
    int red = 0, blue = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const Rgb p = image.pixel(x, y);
        red += p[0] > p[2] + 80;
        blue += p[2] > p[0] + 80;
      }
    }
    QVERIFY2(red > 1000 && blue > 1000, qPrintable(QString("red %1 blue %2").arg(red).arg(blue)));
    const std::vector<Rgb> colours = scene.vertexColours();
    QCOMPARE(int(colours.size()), mesh.vertexCount());
    QCOMPARE(colours[1], divergingColour(lateral[1], range));
    scene.clearColourMap();
    QCOMPARE(scene.vertexColours()[1], bodyColour);
  }
  void nonFiniteShapeIsRefusedAndTheOldOneKept() {
    BodyScene scene;
    const TriangleMesh mesh = body();
    scene.setMesh(mesh.vertices, mesh.faces);
    Vertices bad = mesh.vertices;
    bad(17, 1) = std::numeric_limits<double>::infinity();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, scene.setVertices(bad));
    QVERIFY(scene.vertices().allFinite());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, scene.setVertices(mesh.vertices.topRows(10)));
    QVERIFY_THROWS_EXCEPTION(
        std::invalid_argument,
        scene.setColourMap(Eigen::VectorXd::Zero(3), "x", LengthUnit::Millimetre));
  }
  void overlaysArePickedWhereTheyAreDrawn() {
    BodyScene scene;
    const TriangleMesh mesh = body();
    scene.setMesh(mesh.vertices, mesh.faces);
    scene.setOverlays({{3, ringLoop(10), 0.0}, {8, ringLoop(16), 20.0}});
    scene.setView(View::Front, 1.0);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(300, 300);
    scene.attachTo(*window);
    window->Render();

    // The front-most point of ring 16, on screen.
    const Eigen::Vector3d p = mesh.vertices.row(16 * segments + segments / 4).transpose();
    vtkRenderer* r = scene.renderer();
    r->SetWorldPoint(p.x(), p.y(), p.z() + 1.0, 1.0);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    QCOMPARE(scene.pickMeasurement(d[0], d[1]), std::optional<int>(8));
    QCOMPARE(scene.pickMeasurement(d[0] + 3, d[1] - 2), std::optional<int>(8));
    QCOMPARE(scene.pickMeasurement(5, 5), std::optional<int>());
    // Hidden overlays are not pickable, but the highlighted one is.
    scene.setOverlaysVisible(false);
    QCOMPARE(scene.pickMeasurement(d[0], d[1]), std::optional<int>());
    scene.setHighlight(8);
    QCOMPARE(scene.pickMeasurement(d[0], d[1]), std::optional<int>(8));
    scene.detachFrom(*window);
  }
  void overlaysAreDrawnInTheirErrorColour() {
    BodyScene scene;
    const TriangleMesh mesh = body();
    scene.setMesh(mesh.vertices, mesh.faces);
    scene.setOverlays({{0, ringLoop(10), 40.0}}); // far off: red
    scene.setView(View::Front, 1.0);
    const Image image = renderImage(scene, 300, 300);
    int red = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const Rgb p = image.pixel(x, y);
        red += p[0] > 150 && p[1] < 90 && p[2] < 90;
      }
    QVERIFY2(red > 50, qPrintable(QString("red pixels: %1").arg(red)));
    scene.setOverlaysVisible(false);
    const Image hidden = renderImage(scene, 300, 300);
    red = 0;
    for (int y = 0; y < hidden.height; ++y)
      for (int x = 0; x < hidden.width; ++x) {
        const Rgb p = hidden.pixel(x, y);
        red += p[0] > 150 && p[1] < 90 && p[2] < 90;
      }
    QCOMPARE(red, 0);
  }
};

QTEST_APPLESS_MAIN(BodySceneTest)
#include "BodySceneTest.moc"
