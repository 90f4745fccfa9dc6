#include "render/Snapshot.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <QTemporaryDir>
#include <QtTest>

using namespace mensura::render;

namespace {
Image solid(int w, int h, Rgb c) {
  Image image{w, h, std::vector<unsigned char>(3 * std::size_t(w) * std::size_t(h))};
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = c[i % 3];
  return image;
}
} // namespace

class SnapshotTest : public QObject {
  Q_OBJECT
private slots:
  void tilesAreLaidOutInRows() {
    const Image strip = tileImages(
        {solid(10, 20, {255, 0, 0}), solid(10, 20, {0, 255, 0}), solid(6, 10, {0, 0, 255})}, 2,
        {9, 9, 9});
    QCOMPARE(strip.width, 20);
    QCOMPARE(strip.height, 40);
    QCOMPARE(strip.pixel(0, 0), (Rgb{255, 0, 0}));
    QCOMPARE(strip.pixel(19, 19), (Rgb{0, 255, 0}));
    QCOMPARE(strip.pixel(5, 30), (Rgb{0, 0, 255})); // centred in its cell
    QCOMPARE(strip.pixel(0, 21), (Rgb{9, 9, 9}));
  }
  void pngRoundTrips() {
    Image image = solid(4, 3, {10, 20, 30});
    image.rgb[0] = 200; // top-left pixel differs: the rows must not come back flipped
    QTemporaryDir dir;
    const std::string path = dir.filePath("x.png").toStdString();
    writePng(image, path);
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    QCOMPARE(dims[0], 4);
    QCOMPARE(dims[1], 3);
    // VTK's row 0 is the bottom: the top-left pixel is at (0, height - 1).
    QCOMPARE(static_cast<int>(reader->GetOutput()->GetScalarComponentAsDouble(0, 2, 0, 0)), 200);
    QCOMPARE(static_cast<int>(reader->GetOutput()->GetScalarComponentAsDouble(0, 0, 0, 0)), 10);
    QCOMPARE(encodePng(image).substr(1, 3), std::string("PNG"));
  }
  void unwritablePathIsAnInputError() {
    QVERIFY_THROWS_EXCEPTION(std::exception,
                             writePng(solid(2, 2, {0, 0, 0}), "/nonexistent/dir/x.png"));
  }
};

QTEST_APPLESS_MAIN(SnapshotTest)
#include "SnapshotTest.moc"
