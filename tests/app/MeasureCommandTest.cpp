// Runs the real mensura-cli binary: `measure` on the analytic cylinder set of tests/data/sets,
// checking the printed values against the closed-form answers, and its errors and exit codes.
#include "core/io/Json.h"
#include "core/io/MeshFile.h"
#include "tests/core/io/CylinderSet.h"
#include "tests/app/CliRun.h"

#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>

using namespace mensura;
using mensura::test::CylinderSet;
namespace fs = std::filesystem;

namespace {

const QString setDir = QString(MENSURA_TEST_DATA_DIR) + "/sets/cylinders";

using Run = mensura::test::CliRun;

Run cli(const QStringList& arguments) {
  return mensura::test::runCli(QStringList{"measure"} + arguments);
}

// The measurements of `--json` output, in printed order.
std::vector<std::pair<std::string, double>> parseOutput(const QString& out) {
  const JsonDocument doc = parseJson(out.toStdString(), "stdout");
  const JsonNode root = doc.root();
  root.allowOnly({"units", "measurements"});
  if (root.get("units").asString() != "mm") throw std::runtime_error("units are not mm");
  std::vector<std::pair<std::string, double>> values;
  for (const auto& [name, value] : root.get("measurements").members())
    values.emplace_back(name, value.asNumber());
  return values;
}

// An error run: non-zero exit, nothing on stdout, exactly one line on stderr.
void checkOneLineError(const Run& run, int exitCode, const QString& needle) {
  QCOMPARE(run.exitCode, exitCode);
  QCOMPARE(run.out, QString());
  QVERIFY2(run.err.endsWith('\n') && run.err.count('\n') == 1, qPrintable(run.err));
  QVERIFY2(run.err.contains(needle), qPrintable(run.err));
}

} // namespace

class MeasureCommandTest : public QObject {
  Q_OBJECT
private slots:
  void measuresEverySubjectOfTheSet_data() {
    QTest::addColumn<QString>("mesh");
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("height");
    const char* files[] = {"subjects/c1.ply", "subjects/c2.ply", "subjects/c3.obj"};
    for (int i = 0; i < 3; ++i)
      QTest::newRow(files[i]) << QString(files[i]) << CylinderSet::subjects[i].radius
                              << CylinderSet::subjects[i].height;
  }
  void measuresEverySubjectOfTheSet() {
    QFETCH(QString, mesh);
    QFETCH(double, radius);
    QFETCH(double, height);
    const Run run = cli({"--set", setDir, "--mesh", setDir + "/" + mesh, "--json"});
    QCOMPARE(run.err, QString());
    QCOMPARE(run.exitCode, 0);
    const auto values = parseOutput(run.out);
    const auto expected = CylinderSet::expected(radius, height);
    const MeasurementSet set = CylinderSet::measurementSet();
    QCOMPARE(values.size(), set.measurements.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      QCOMPARE(values[i].first, set.measurements[i].name); // in the set's order
      const double want = expected.at(values[i].first);
      QVERIFY2(std::abs(values[i].second - want) <= 1e-9 * want,
               qPrintable(QString("%1: %2 vs %3")
                              .arg(QString::fromStdString(values[i].first))
                              .arg(values[i].second, 0, 'g', 17)
                              .arg(want, 0, 'g', 17)));
    }
  }

  void printsTheExactJsonShape() {
    const Run run = cli({"--set", setDir, "--mesh", setDir + "/subjects/c2.ply", "--json"});
    QCOMPARE(run.exitCode, 0);
    QVERIFY(run.out.startsWith("{\"units\":\"mm\",\"measurements\":{\"stature\":1200,"));
    QVERIFY(run.out.endsWith("}}\n"));
    QCOMPARE(run.out.count('\n'), 1);
  }

  void measuresAMeshOutsideTheSet() {
    // Any mesh registered to the template: a cylinder that is no subject of the set.
    QTemporaryDir dir;
    const QString file = dir.filePath("wide.ply");
    writeMesh(file.toStdString(), CylinderSet::mesh(150.0, 1700.0));
    const Run run = cli({"--set", setDir + "/manifest.json", "--mesh", file, "--json"});
    QCOMPARE(run.exitCode, 0);
    const auto expected = CylinderSet::expected(150.0, 1700.0);
    for (const auto& [name, value] : parseOutput(run.out))
      QVERIFY(std::abs(value - expected.at(name)) <= 1e-9 * expected.at(name));
  }

  void printsAReadableTableByDefault() {
    const Run run = cli({"--set", setDir, "--mesh", setDir + "/subjects/c1.ply"});
    QCOMPARE(run.exitCode, 0);
    QCOMPARE(run.err, QString());
    QVERIFY(run.out.contains("9 measurements"));
    const QStringList lines = run.out.split('\n');
    const auto row = [&](const QString& name) {
      for (const QString& line : lines)
        if (line.startsWith(name + " ")) return line.simplified();
      return QString();
    };
    QCOMPARE(row("stature"), QString("stature 1000.000 height Stature"));
    QCOMPARE(row("chord"), QString("chord 141.421 euclidean Quarter chord"));
    QCOMPARE(row("sagittal"), QString("sagittal 2400.000 circumference Sagittal"));
  }

  void measuresAnAdHocCircumference() {
    // A plane through the axis point at y = 500 (inside the body, not on the surface) with
    // normal +y: the regular 12-gon of radius 100.
    const Run run =
        cli({"--mesh", setDir + "/subjects/c1.ply", "--circumference", "0,500,0,0,1,0", "--json"});
    QCOMPARE(run.err, QString());
    QCOMPARE(run.exitCode, 0);
    const auto values = parseOutput(run.out);
    QCOMPARE(values.size(), std::size_t{1});
    QCOMPARE(values[0].first, std::string("circumference"));
    QVERIFY(std::abs(values[0].second - 24 * 100 * std::sin(M_PI / 12)) < 1e-9);

    // Through the axis with normal +x: the 2h x 2r rectangle of the sagittal section.
    const Run sagittal =
        cli({"--mesh", setDir + "/subjects/c3.obj", "--circumference", "0,450,0,1,0,0", "--json"});
    QCOMPARE(sagittal.exitCode, 0);
    QVERIFY(std::abs(parseOutput(sagittal.out)[0].second - (2 * 900 + 4 * 80)) < 1e-9);

    const Run table =
        cli({"--mesh", setDir + "/subjects/c1.ply", "--circumference", "0,500,0,0,2,0"});
    QCOMPARE(table.exitCode, 0);
    QVERIFY(table.out.contains("circumference"));
    QVERIFY(table.out.contains(QString::number(24 * 100 * std::sin(M_PI / 12), 'f', 3)));
  }

  void helpListsEveryOption() {
    const Run run = cli({"--help"});
    QCOMPARE(run.exitCode, 0);
    for (const char* option :
         {"--set DIR", "--mesh FILE", "--circumference PX,PY,PZ,NX,NY,NZ", "--json", "--help"})
      QVERIFY2(run.out.contains(option), option);
  }

  void refusesBadInputWithOneLine() {
    QTemporaryDir dir;
    // A mesh of another topology than the set's.
    const QString other = dir.filePath("other.ply");
    TriangleMesh mesh = CylinderSet::mesh(100.0, 1000.0);
    mesh.vertices.conservativeResize(mesh.vertices.rows() + 1, 3);
    mesh.vertices.row(mesh.vertices.rows() - 1) << 0, 500, 0;
    writeMesh(other.toStdString(), mesh);
    checkOneLineError(cli({"--set", setDir, "--mesh", other}), 1,
                      other + ": has 63 vertices, the template (the template of " + setDir +
                          ") has 62");

    // The set's own mesh left in metres: refused, saying so and how to fix it.
    const QString metres = dir.filePath("metres.ply");
    TriangleMesh small = readMesh((setDir + "/subjects/c2.ply").toStdString());
    small.vertices /= 1000.0;
    writeMesh(metres.toStdString(), small);
    checkOneLineError(cli({"--set", setDir, "--mesh", metres}), 1,
                      metres + ": the mesh is 1.2 mm tall along the set's up axis");
    QVERIFY(cli({"--set", setDir, "--mesh", metres}).err.contains("look like metres (1200 mm)"));

    checkOneLineError(cli({"--set", setDir, "--mesh", dir.filePath("absent.ply")}), 1,
                      dir.filePath("absent.ply") + ": file not found");
    checkOneLineError(cli({"--set", dir.filePath("no-set"), "--mesh", other}), 1,
                      dir.filePath("no-set") + ": folder not found");
    checkOneLineError(cli({"--set", dir.path(), "--mesh", other}), 1,
                      dir.filePath("manifest.json") + ": file not found");

    // A broken set: the manifest's own error, with its line.
    fs::copy(setDir.toStdString(), dir.filePath("broken").toStdString(),
             fs::copy_options::recursive);
    const QString manifest = dir.filePath("broken/manifest.json");
    QFile file(manifest);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QByteArray text = file.readAll().replace("\"units\": \"mm\"", "\"units\": \"inch\"");
    file.close();
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(text);
    file.close();
    checkOneLineError(cli({"--set", dir.filePath("broken"), "--mesh", other}), 1,
                      manifest + ":6: \"units\" must be \"mm\", not \"inch\"");

    // A malformed mesh file.
    const QString garbage = dir.filePath("garbage.obj");
    QFile g(garbage);
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write("v 0 0 0\nv 1 0 0\nf 1 2 3\n");
    g.close();
    checkOneLineError(cli({"--mesh", garbage, "--circumference", "0,0,0,0,1,0"}), 1,
                      garbage + ":3: ");

    // The plane misses the mesh.
    checkOneLineError(
        cli({"--mesh", setDir + "/subjects/c1.ply", "--circumference", "0,5000,0,0,1,0"}), 1,
        setDir + "/subjects/c1.ply: ");
  }

  void refusesBadUsageWithExitCode2() {
    const QString mesh = setDir + "/subjects/c1.ply";
    checkOneLineError(cli({"--set", setDir}), 2, "--mesh is required");
    checkOneLineError(cli({"--mesh", mesh}), 2, "give either --set DIR or --circumference");
    checkOneLineError(cli({"--set", setDir, "--mesh", mesh, "--circumference", "0,0,0,0,1,0"}), 2,
                      "give either --set DIR or --circumference");
    checkOneLineError(cli({"--mesh", mesh, "--circumference", "0,500,0,0,1"}), 2,
                      "--circumference needs six numbers PX,PY,PZ,NX,NY,NZ, not '0,500,0,0,1'");
    checkOneLineError(cli({"--mesh", mesh, "--circumference", "0,500,x,0,1,0"}), 2,
                      "'x' is not a number");
    checkOneLineError(cli({"--mesh", mesh, "--circumference", "0,500,0,0,0,0"}), 2,
                      "the normal NX,NY,NZ is zero");
    checkOneLineError(cli({"--mesh", mesh, "--circumference", "0,500,0,0,1,0,"}), 2,
                      "needs six numbers");
    checkOneLineError(cli({"--mesh", mesh, "--colour", "red"}), 2, "unknown option --colour");
  }
};

QTEST_APPLESS_MAIN(MeasureCommandTest)
#include "MeasureCommandTest.moc"
