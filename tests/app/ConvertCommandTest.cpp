// Runs the real mensura-cli convert: a registered subject (mm, Y up) to every format in every
// unit and axis convention, read back by Mensura's readers and by assimp: counts kept, the box
// exactly the converted one; metre scans with Z up back to millimetres; the one-line errors.
#include "core/io/MeshFile.h"
#include "tests/app/AssimpInfo.h"
#include "tests/app/CliRun.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace mensura;

namespace {

using Run = mensura::test::CliRun;
const QString setDir = QString(MENSURA_TEST_DATA_DIR) + "/sets/cylinders";
const QString subject = setDir + "/subjects/c2.ply"; // radius 100, height 1200, Y up

Run convert(const QStringList& arguments) {
  return test::runCli(QStringList{"convert"} + arguments);
}

Eigen::Matrix<double, 2, 3> bounds(const Vertices& v) {
  Eigen::Matrix<double, 2, 3> b;
  b.row(0) = v.colwise().minCoeff();
  b.row(1) = v.colwise().maxCoeff();
  return b;
}

} // namespace

class ConvertCommandTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  TriangleMesh source_;

  QString file(const QString& name) const { return dir_.filePath(name); }

private slots:
  void initTestCase() { source_ = readMesh(subject.toStdString()); }

  void convertsWithUnitAndAxis_data() {
    QTest::addColumn<QString>("out");
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<double>("divisor");
    QTest::addColumn<bool>("zUp"); // (x, y, z) -> (x, -z, y)
    QTest::newRow("obj cm z") << "a.obj" << QStringList{"--units", "cm", "--up", "z"} << 10.0 << true;
    QTest::newRow("ply in") << "b.ply" << QStringList{"--units", "in"} << 25.4 << false;
    QTest::newRow("stl m z") << "c.stl" << QStringList{"--units", "m", "--up", "z"} << 1000.0 << true;
    QTest::newRow("glb") << "d.glb" << QStringList{} << 1000.0 << false;
  }
  void convertsWithUnitAndAxis() {
    QFETCH(QString, out);
    QFETCH(QStringList, options);
    QFETCH(double, divisor);
    QFETCH(bool, zUp);
    const Run run = convert(QStringList{"--in", subject, "--out", file(out)} + options);
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains("62 vertices"), qPrintable(run.out));

    Eigen::Matrix<double, 2, 3> want = bounds(source_.vertices) / divisor;
    if (zUp) { // y' = -z, z' = y
      want.col(1) = -bounds(source_.vertices).col(2).reverse() / divisor;
      want.col(2) = bounds(source_.vertices).col(1) / divisor;
    }
    const bool isFloat = out.endsWith(".stl") || out.endsWith(".glb");
    if (!out.endsWith(".glb")) {
      const TriangleMesh back = readMesh(file(out).toStdString());
      QCOMPARE(back.vertexCount(), source_.vertexCount());
      QCOMPARE(back.faceCount(), source_.faceCount());
      const auto got = bounds(back.vertices);
      for (int r = 0; r < 2; ++r)
        for (int k = 0; k < 3; ++k)
          QCOMPARE(got(r, k), isFloat ? double(float(want(r, k))) : want(r, k));
    }
    if (!test::haveAssimp()) QSKIP("assimp (assimp-utils) is not installed");
    const auto info = test::assimpInfo(file(out));
    QVERIFY2(info, qPrintable(file(out)));
    QCOMPARE(info->faces, source_.faceCount());
    if (!out.endsWith(".stl")) // assimp keeps STL's three corners per facet apart
      QCOMPARE(info->vertices, source_.vertexCount());
    for (int k = 0; k < 3; ++k) {
      QVERIFY2(std::abs(info->minimum[std::size_t(k)] - want(0, k)) < 1e-6 * std::max(1.0, std::abs(want(0, k))),
               qPrintable(info->text));
      QVERIFY2(std::abs(info->maximum[std::size_t(k)] - want(1, k)) < 1e-6 * std::max(1.0, std::abs(want(1, k))),
               qPrintable(info->text));
    }
  }

  void metreScansWithZUpComeBackInMillimetres() {
    // A scan as a lab delivers it (metres, Z up), then back to Mensura's millimetres.
    QCOMPARE(convert({"--in", subject, "--out", file("scan.obj"), "--units", "m", "--up", "z",
                      "--quiet"}).exitCode, 0);
    const Run run = convert({"--in", file("scan.obj"), "--out", file("scan-mm.ply"),
                             "--from-units", "m", "--from-up", "z", "--from-front", "-y"});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains("in mm with +z up"), qPrintable(run.out));
    const TriangleMesh back = readMesh(file("scan-mm.ply").toStdString());
    QCOMPARE(back.faces, source_.faces); // vertex order kept: still registered
    // Z up now: the height along z, 1200 mm up to the rounding of metres and back.
    const double height = back.vertices.col(2).maxCoeff() - back.vertices.col(2).minCoeff();
    QVERIFY2(std::abs(height - 1200.0) < 1e-9, qPrintable(QString::number(height, 'g', 17)));
  }

  void refusesWithOneLine() {
    const auto check = [](const Run& run, int code, const QString& needle) {
      QVERIFY2(run.exitCode == code, qPrintable(QString::number(run.exitCode) + " " + run.err));
      QVERIFY2(run.err.count('\n') == 1 && run.err.contains(needle), qPrintable(run.err));
    };
    check(convert({"--in", subject, "--out", file("x.glb"), "--units", "mm"}), 1,
          file("x.glb") + ": glTF is always in metres with +Y up");
    check(convert({"--in", subject, "--out", file("x.off")}), 2, "--out must end in");
    check(convert({"--in", subject, "--out", file("x.ply"), "--units", "km"}), 2,
          "--units must be mm, cm, m or in, not 'km'");
    check(convert({"--in", subject, "--out", file("x.ply"), "--from-up", "w"}), 2,
          "--from-up must be x, y, z, -x, -y or -z, not 'w'");
    check(convert({"--in", subject, "--out", file("x.ply"), "--from-up", "z", "--from-front", "-z"}),
          2, "perpendicular");
    check(convert({"--in", file("absent.obj"), "--out", file("x.ply")}), 1,
          file("absent.obj") + ": file not found");
    QVERIFY(!QFile::exists(file("x.glb")) && !QFile::exists(file("x.ply")));
  }
};

QTEST_GUILESS_MAIN(ConvertCommandTest)
#include "ConvertCommandTest.moc"
