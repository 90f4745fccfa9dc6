// compare-images ACTUAL BASELINE: passes (exit 0) when two pictures of one size differ by little,
// as renders of the same scene on another Mesa or another font hinting do; exits 1 saying how
// much they differ otherwise, 2 when either cannot be read. Used by the image baseline tests
// (tests/render/ImageBaselineTest.cmake).
//
// A pixel "differs" when one of its channels is off by more than 48 of 255. The pictures match
// when at most 1 % of the pixels differ and the mean channel difference is under 4.

#include <QColor>
#include <QImage>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: compare-images ACTUAL BASELINE\n");
    return 2;
  }
  const QImage actual(QString::fromLocal8Bit(argv[1]));
  const QImage baseline(QString::fromLocal8Bit(argv[2]));
  for (const auto& [image, path] : {std::pair{&actual, argv[1]}, std::pair{&baseline, argv[2]}})
    if (image->isNull()) {
      std::fprintf(stderr, "compare-images: %s: cannot be read as a picture\n", path);
      return 2;
    }
  if (actual.size() != baseline.size()) {
    std::fprintf(stderr, "compare-images: %s is %dx%d, the baseline %s %dx%d\n", argv[1],
                 actual.width(), actual.height(), argv[2], baseline.width(), baseline.height());
    return 1;
  }
  const QImage a = actual.convertToFormat(QImage::Format_RGB32);
  const QImage b = baseline.convertToFormat(QImage::Format_RGB32);
  long differing = 0;
  double sum = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
      const int d[3] = {std::abs(p.red() - q.red()), std::abs(p.green() - q.green()),
                        std::abs(p.blue() - q.blue())};
      sum += d[0] + d[1] + d[2];
      differing += *std::max_element(d, d + 3) > 48;
    }
  const double pixels = double(a.width()) * a.height();
  const double share = 100.0 * double(differing) / pixels, mean = sum / (3.0 * pixels);
  std::printf("%s: %.2f %% of the pixels differ from %s, mean channel difference %.2f\n", argv[1],
              share, argv[2], mean);
  return share <= 1.0 && mean < 4.0 ? 0 : 1;
}
