// Exports round-trip in every format with the unit and the axis applied: the bounding box read
// back is exactly the converted one (for float formats, the converted value rounded to float),
// the counts are right, the normals are there, and the unit and the up axis are in the file.
// glTF is read back with tinygltf and its bytes checked against the specification's layout
// (12-byte header, a JSON chunk and a BIN chunk, each 4-byte aligned).
#include "core/io/MeshExport.h"

#include "MeshTestSupport.h"
#include "core/io/FileBytes.h"
#include "core/io/Json.h"
#include "core/mesh/AnalyticShapes.h"

#include <Eigen/LU>
#include <QtTest>
#include <tiny_gltf.h>

#include <cstring>

namespace fs = std::filesystem;
using namespace mensura;

namespace {

// A box away from the origin with coordinates that are not round in any unit.
TriangleMesh sampleBody() {
  return translated(box({312.5, 241.0, 1703.25}, 3), {-150.125, 3.5, 12.75});
}

// Bounding box corners as rows: min, max.
Eigen::Matrix<double, 2, 3> bounds(const Vertices& v) {
  Eigen::Matrix<double, 2, 3> b;
  b.row(0) = v.colwise().minCoeff();
  b.row(1) = v.colwise().maxCoeff();
  return b;
}

// The expected box after the export: output axis k is `sign[k]` times input axis `from[k]`,
// in mm / `divisor`; rounded to float for the float formats.
Eigen::Matrix<double, 2, 3> expectedBounds(const Vertices& v, std::array<int, 3> from,
                                           std::array<int, 3> sign, double divisor,
                                           bool toFloat) {
  const Eigen::Matrix<double, 2, 3> in = bounds(v);
  Eigen::Matrix<double, 2, 3> out;
  for (int k = 0; k < 3; ++k) {
    const int j = from[static_cast<std::size_t>(k)];
    const bool flip = sign[static_cast<std::size_t>(k)] < 0;
    out(0, k) = (flip ? -in(1, j) : in(0, j)) / divisor;
    out(1, k) = (flip ? -in(0, j) : in(1, j)) / divisor;
    if (toFloat)
      for (int r = 0; r < 2; ++r) out(r, k) = double(float(out(r, k)));
  }
  return out;
}

std::uint32_t le32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v; // the test machines are little-endian, as glTF is
}

} // namespace

class MeshExportTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  fs::path temp(const QString& name) const { return fs::path(dir_.filePath(name).toStdString()); }

private slots:
  void unitsAndAxesParse() {
    QCOMPARE(lengthUnitFromString("in"), std::optional(LengthUnit::Inch));
    QCOMPARE(lengthUnitFromString("m"), std::optional(LengthUnit::Metre));
    QVERIFY(!lengthUnitFromString("km"));
    QCOMPARE(millimetresPer(LengthUnit::Inch), 25.4);
    QCOMPARE(exportUpFromString("z"), std::optional(ExportUp::Z));
    QVERIFY(!exportUpFromString("x"));
  }

  void rotationsAreProperAndMapUpAndFront() {
    const BodyAxes zUp{Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()};
    const BodyAxes yUp{};
    for (const BodyAxes& axes : {zUp, yUp})
      for (const ExportUp up : {ExportUp::Y, ExportUp::Z}) {
        const Eigen::Matrix3d r = exportRotation(axes, up);
        QCOMPARE(r.determinant(), 1.0); // a rotation: no mirror image
        const Eigen::Vector3d wantUp =
            up == ExportUp::Y ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d wantFront =
            up == ExportUp::Y ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(-Eigen::Vector3d::UnitY());
        QCOMPARE(Eigen::Vector3d(r * axes.up), wantUp);
        QCOMPARE(Eigen::Vector3d(r * axes.front), wantFront);
      }
    QCOMPARE(upAxisName(zUp, ExportUp::AsIs), std::string("+z"));
    QCOMPARE(upAxisName(zUp, ExportUp::Y), std::string("+y"));
    QCOMPARE(upAxisName({-Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()}, ExportUp::AsIs),
             std::string("-x"));
  }

  void roundTripsWithUnitAndAxis_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("unit"); // "" = the format's default
    QTest::addColumn<QString>("up");   // "" = as the set has it
    QTest::addColumn<bool>("zUpSet");  // the set's axes: up +z, front -y (else up +y, front +z)
    QTest::addColumn<QString>("expectUnit");
    QTest::addColumn<QString>("expectUp");
    // Output axis k comes from input axis from[k] with sign[k].
    QTest::addColumn<QVector<int>>("from");
    QTest::addColumn<QVector<int>>("sign");
    // Z-up scans to a Y-up tool: (x, y, z) -> (x, z, -y).
    QTest::newRow("obj m y") << "a.obj" << "m" << "y" << true << "m" << "+y"
                             << QVector<int>{0, 2, 1} << QVector<int>{1, 1, -1};
    // Y-up set to a Z-up tool: (x, y, z) -> (x, -z, y).
    QTest::newRow("ply in z") << "b.ply" << "in" << "z" << false << "in" << "+z"
                              << QVector<int>{0, 2, 1} << QVector<int>{1, -1, 1};
    QTest::newRow("ply mm as-is") << "c.ply" << "" << "" << true << "mm" << "+z"
                                  << QVector<int>{0, 1, 2} << QVector<int>{1, 1, 1};
    QTest::newRow("obj cm z, already z") << "d.obj" << "cm" << "z" << true << "cm" << "+z"
                                         << QVector<int>{0, 1, 2} << QVector<int>{1, 1, 1};
    QTest::newRow("stl cm y") << "e.stl" << "cm" << "y" << true << "cm" << "+y"
                              << QVector<int>{0, 2, 1} << QVector<int>{1, 1, -1};
    QTest::newRow("stl mm as-is") << "f.stl" << "" << "" << false << "mm" << "+y"
                                  << QVector<int>{0, 1, 2} << QVector<int>{1, 1, 1};
  }
  void roundTripsWithUnitAndAxis() {
    QFETCH(QString, file);
    QFETCH(QString, unit);
    QFETCH(QString, up);
    QFETCH(bool, zUpSet);
    QFETCH(QString, expectUnit);
    QFETCH(QString, expectUp);
    QFETCH(QVector<int>, from);
    QFETCH(QVector<int>, sign);
    const TriangleMesh body = sampleBody();
    const BodyAxes axes = zUpSet ? BodyAxes{Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()}
                                 : BodyAxes{};
    ExportOptions options;
    if (!unit.isEmpty()) options.unit = lengthUnitFromString(unit.toStdString());
    if (!up.isEmpty()) options.up = exportUpFromString(up.toStdString());
    const fs::path path = temp(file);
    exportMesh(path, body, axes, options);

    MeshReadReport report;
    const TriangleMesh back = readMesh(path, {}, &report);
    const bool isStl = file.endsWith(".stl");
    if (!isStl) { // STL welds its corners by first appearance: same counts, other numbering
      QCOMPARE(back.faces, body.faces);
    }
    QCOMPARE(back.vertexCount(), body.vertexCount());
    QCOMPARE(back.faceCount(), body.faceCount());
    QCOMPARE(report.boundaryEdges, 0L);
    const auto expected = expectedBounds(
        body.vertices, {from[0], from[1], from[2]}, {sign[0], sign[1], sign[2]},
        millimetresPer(*lengthUnitFromString(expectUnit.toStdString())), isStl);
    const auto got = bounds(back.vertices);
    for (int r = 0; r < 2; ++r)
      for (int k = 0; k < 3; ++k)
        QVERIFY2(got(r, k) == expected(r, k),
                 qPrintable(QString("bound (%1, %2): %3, expected %4")
                                .arg(r).arg(k).arg(got(r, k), 0, 'g', 17)
                                .arg(expected(r, k), 0, 'g', 17)));

    // The unit and the axis are in the file; normals are there by default.
    const std::string bytes = readFileBytes(path, 1 << 26);
    const std::string units = "units: " + expectUnit.toStdString();
    const std::string upText = "up: " + expectUp.toStdString();
    QVERIFY2(bytes.find(units) != std::string::npos, units.c_str());
    QVERIFY2(bytes.find(upText) != std::string::npos, upText.c_str());
    if (file.endsWith(".obj")) {
      QCOMPARE(QByteArray::fromStdString(bytes).count("\nvn "), qsizetype(body.vertexCount()));
      const auto corner = [&](int k) {
        return std::to_string(body.faces(0, k) + 1) + "//" + std::to_string(body.faces(0, k) + 1);
      };
      const std::string firstFace = "\nf " + corner(0) + " " + corner(1) + " " + corner(2) + "\n";
      QVERIFY2(bytes.find(firstFace) != std::string::npos, firstFace.c_str());
    } else if (file.endsWith(".ply")) {
      QVERIFY(bytes.find("property double nx\nproperty double ny\nproperty double nz\n") !=
              std::string::npos);
    } else {
      QVERIFY(!bytes.starts_with("solid")); // would look like ASCII STL to some readers
      QCOMPARE(bytes.size(), 84 + 50 * std::size_t(body.faceCount()));
    }
  }

  void normalsCanBeLeftOut() {
    ExportOptions options;
    options.normals = false;
    exportMesh(temp("plain.obj"), sampleBody(), {}, options);
    const std::string bytes = readFileBytes(temp("plain.obj"), 1 << 26);
    QVERIFY(bytes.find("\nvn ") == std::string::npos);
    QVERIFY(bytes.find("//") == std::string::npos);
  }

  void glbFollowsTheSpecAndReadsBack() {
    const TriangleMesh body = sampleBody();
    const BodyAxes zUp{Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()};
    VertexColours colours(body.vertexCount(), 3);
    for (int i = 0; i < body.vertexCount(); ++i)
      colours.row(i) << std::uint8_t(i % 256), 255, 0;
    ExportOptions options;
    options.colours = &colours;
    const fs::path path = temp("body.glb");
    exportMesh(path, body, zUp, options); // no unit given: glTF's metres and +Y
    const std::string bytes = readFileBytes(path, 1 << 26);

    // The layout of glTF 2.0 section 4.4: header, then chunks of 4-byte-aligned lengths.
    QVERIFY(bytes.size() >= 28);
    QCOMPARE(bytes.substr(0, 4), std::string("glTF"));
    QCOMPARE(le32(bytes, 4), 2u);
    QCOMPARE(std::size_t(le32(bytes, 8)), bytes.size());
    const std::uint32_t jsonLength = le32(bytes, 12);
    QCOMPARE(le32(bytes, 16), 0x4E4F534Au); // "JSON"
    QCOMPARE(jsonLength % 4, 0u);
    const std::size_t binAt = 20 + jsonLength;
    const std::uint32_t binLength = le32(bytes, binAt);
    QCOMPARE(le32(bytes, binAt + 4), 0x004E4942u); // "BIN\0"
    QCOMPARE(binLength % 4, 0u);
    QCOMPARE(binAt + 8 + binLength, bytes.size());
    // The JSON chunk is strict JSON (Mensura's own parser) with the unit in the asset's extras.
    const JsonDocument json = parseJson(bytes.substr(20, jsonLength), "body.glb");
    const JsonNode asset = json.root().get("asset");
    QCOMPARE(asset.get("version").asString(), std::string("2.0"));
    QCOMPARE(asset.get("extras").get("unit").asString(), std::string("m"));
    QCOMPARE(asset.get("extras").get("up").asString(), std::string("+y"));
    // Vertex positions, normals and colours packed: 3 x 12 bytes per vertex, 12 per triangle.
    QCOMPARE(std::size_t(binLength),
             std::size_t(36 * body.vertexCount() + 12 * body.faceCount()));

    // Read back with tinygltf: counts, indices and the POSITION bounds the spec requires.
    tinygltf::TinyGLTF reader;
    tinygltf::Model model;
    std::string error, warning;
    QVERIFY2(reader.LoadBinaryFromMemory(&model, &error, &warning,
                                         reinterpret_cast<const unsigned char*>(bytes.data()),
                                         unsigned(bytes.size())),
             error.c_str());
    QCOMPARE(model.meshes.size(), std::size_t{1});
    const tinygltf::Primitive& p = model.meshes[0].primitives.at(0);
    QCOMPARE(p.mode, TINYGLTF_MODE_TRIANGLES);
    for (const char* attribute : {"POSITION", "NORMAL", "COLOR_0"})
      QCOMPARE(model.accessors.at(std::size_t(p.attributes.at(attribute))).count,
               std::size_t(body.vertexCount()));
    const tinygltf::Accessor& indices = model.accessors.at(std::size_t(p.indices));
    QCOMPARE(indices.count, std::size_t(3 * body.faceCount()));
    QCOMPARE(indices.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    const tinygltf::Accessor& position = model.accessors.at(std::size_t(p.attributes.at("POSITION")));
    // Z-up scan in mm to glTF: (x, y, z) mm -> (x, z, -y) m, as float.
    const auto expected =
        expectedBounds(body.vertices, {0, 2, 1}, {1, 1, -1}, 1000.0, true);
    for (int k = 0; k < 3; ++k) {
      QCOMPARE(position.minValues.at(std::size_t(k)), expected(0, k));
      QCOMPARE(position.maxValues.at(std::size_t(k)), expected(1, k));
    }
    // The first triangle's indices as written.
    const tinygltf::BufferView& view = model.bufferViews.at(std::size_t(indices.bufferView));
    std::uint32_t first[3];
    std::memcpy(first, model.buffers[0].data.data() + view.byteOffset + indices.byteOffset, 12);
    for (int k = 0; k < 3; ++k) QCOMPARE(int(first[k]), body.faces(0, k));
    // The colours are linear: sRGB 255 stays 1, 0 stays 0.
    const tinygltf::Accessor& colour = model.accessors.at(std::size_t(p.attributes.at("COLOR_0")));
    const tinygltf::BufferView& cv = model.bufferViews.at(std::size_t(colour.bufferView));
    float rgb[3];
    std::memcpy(rgb, model.buffers[0].data.data() + cv.byteOffset + colour.byteOffset, 12);
    QCOMPARE(rgb[0], 0.0f);
    QCOMPARE(rgb[1], 1.0f);
    QCOMPARE(rgb[2], 0.0f);
  }

  void glbRefusesOtherUnitsAndAxes() {
    ExportOptions mm;
    mm.unit = LengthUnit::Millimetre;
    test::expectInputError([&] { exportMesh(temp("x.glb"), sampleBody(), {}, mm); }, "x.glb",
                           "glTF is always in metres with +Y up", -1);
    ExportOptions z;
    z.up = ExportUp::Z;
    test::expectInputError([&] { exportMesh(temp("x.glb"), sampleBody(), {}, z); }, "x.glb",
                           "glTF is always in metres with +Y up", -1);
    QVERIFY(!fs::exists(temp("x.glb")));
    ExportOptions metresY;
    metresY.unit = LengthUnit::Metre;
    metresY.up = ExportUp::Y;
    exportMesh(temp("x.glb"), sampleBody(), {}, metresY);
    QVERIFY(fs::exists(temp("x.glb")));
  }

  void refusesFormatsItDoesNotWriteOrRead() {
    test::expectInputError([&] { exportMesh(temp("x.off"), sampleBody(), {}); }, "x.off",
                           "Mensura does not write '.off' files", -1);
    test::expectInputError([&] { exportMesh(temp("x.dae"), sampleBody(), {}); }, "x.dae",
                           "unknown mesh extension '.dae'; Mensura writes .obj, .ply, .stl and .glb",
                           -1);
    exportMesh(temp("r.glb"), sampleBody(), {});
    test::expectInputError([&] { readMesh(temp("r.glb")); }, "r.glb",
                           "Mensura does not read '.glb' files", -1);
  }
};

QTEST_APPLESS_MAIN(MeshExportTest)
#include "MeshExportTest.moc"
