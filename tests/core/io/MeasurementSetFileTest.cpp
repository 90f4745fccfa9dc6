#include "core/io/MeasurementSetFile.h"

#include "core/common/InputError.h"
#include "tests/support/RandomEdits.h"

#include <QTemporaryDir>
#include <QtTest>

#include <random>

using namespace mensura;
using namespace std::literals;

namespace {

// A definition file using every kind; the landmark and part numbers fit a 100-vertex,
// 200-face template.
const char* const allKinds = R"({
  "format": "mensura-measurements",
  "version": 1,
  "landmarks": {"crown": 99, "heel": 0, "left": 10, "right": 20, "front": 30, "back": 40},
  "parts": {"torso": [[100, 149], 160, [150, 155]], "leg": [[0, 9]]},
  "measurements": [
    {"name": "stature", "kind": "height", "top": "crown", "ansur_column": "stature"},
    {"name": "crown_to_heel", "label": "Crown to heel", "kind": "height", "top": "crown",
     "bottom": "heel"},
    {"name": "breadth", "group": "breadths", "kind": "euclidean", "from": "left", "to": "right"},
    {"name": "arc", "kind": "geodesic", "from": "left", "to": 55},
    {"name": "waist", "kind": "circumference", "point": "front", "normal": [0, 2, 0],
     "part": "torso"},
    {"name": "tilted", "kind": "circumference", "point": 7, "normal_along": ["heel", "crown"]},
    {"name": "knee", "kind": "composite",
     "paths": [["front", "left"], ["left", "back"], ["back", "right"], ["right", "front"]]},
    {"name": "body_mass", "kind": "mass", "density": 1012.5, "ansur_column": "weightkg"}
  ]
})";

const TopologySize smallTemplate{100, 200};

// The message of the InputError that parsing `text` throws, or "".
QString parseError(const std::string& text, std::optional<TopologySize> topology = smallTemplate,
                   const Limits& limits = defaultLimits) {
  try {
    parseMeasurementSet(parseJson(text, "set/measurements.json"), topology, limits);
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

// A one-measurement document with the landmarks and parts of allKinds.
std::string withMeasurement(const std::string& measurement) {
  std::string text = R"({"format": "mensura-measurements", "version": 1,
  "landmarks": {"crown": 99, "heel": 0, "left": 10},
  "parts": {"torso": [[100, 149]]},
  "measurements": [
)";
  return text.append(measurement).append("\n]}");
}

} // namespace

class MeasurementSetFileTest : public QObject {
  Q_OBJECT
private slots:
  void parsesEveryKind() {
    const MeasurementSet set =
        parseMeasurementSet(parseJson(allKinds, "measurements.json"), smallTemplate);
    QCOMPARE(set.landmarks.size(), std::size_t{6});
    QCOMPARE(set.landmarks.at("crown"), 99);
    QCOMPARE(set.parts.size(), std::size_t{2});
    QCOMPARE(set.parts[0].name, std::string("torso"));
    std::vector<int> torso;
    for (int i = 100; i <= 155; ++i)
      torso.push_back(i);
    torso.push_back(160);
    QCOMPARE(set.parts[0].faces, torso); // ranges merged, sorted and unique
    QCOMPARE(set.measurements.size(), std::size_t{8});

    const MeasurementDefinition& stature = set.measurements[0];
    QCOMPARE(stature.kind(), MeasurementKind::Height);
    QCOMPARE(std::get<HeightDefinition>(stature.shape).top, 99);
    QCOMPARE(std::get<HeightDefinition>(stature.shape).bottom, -1);
    QCOMPARE(stature.group, MeasurementGroup::Heights); // from the kind
    QCOMPARE(stature.label, std::string("Stature"));    // from the body measurement catalogue
    QCOMPARE(stature.ansurColumn, std::string("stature"));

    const MeasurementDefinition& crownToHeel = set.measurements[1];
    QCOMPARE(crownToHeel.label, std::string("Crown to heel"));
    QCOMPARE(std::get<HeightDefinition>(crownToHeel.shape).bottom, 0);

    const MeasurementDefinition& breadth = set.measurements[2];
    QCOMPARE(breadth.group, MeasurementGroup::Breadths);
    QCOMPARE(breadth.label, std::string("breadth")); // not in the catalogue: the name
    QCOMPARE(std::get<EuclideanDefinition>(breadth.shape).from, 10);
    QCOMPARE(std::get<EuclideanDefinition>(breadth.shape).to, 20);

    const auto& arc = std::get<GeodesicDefinition>(set.measurements[3].shape);
    QCOMPARE(arc.to, 55); // a vertex index instead of a landmark name
    QCOMPARE(set.measurements[3].group, MeasurementGroup::Lengths);

    const auto& waist = std::get<CircumferenceDefinition>(set.measurements[4].shape);
    QCOMPARE(waist.point, 30);
    QCOMPARE(waist.part, 0);
    QVERIFY((waist.normal - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15); // normalised
    QVERIFY(!waist.normalAxis);
    QCOMPARE(set.measurements[4].group, MeasurementGroup::Circumferences);

    const auto& tilted = std::get<CircumferenceDefinition>(set.measurements[5].shape);
    QCOMPARE(tilted.part, -1); // whole mesh
    QVERIFY(tilted.normalAxis.has_value());
    QCOMPARE((*tilted.normalAxis)[0], 0);
    QCOMPARE((*tilted.normalAxis)[1], 99);

    const auto& knee = std::get<CompositeDefinition>(set.measurements[6].shape);
    QCOMPARE(knee.paths.size(), std::size_t{4});
    QCOMPARE(knee.paths[1].from, 10);
    QCOMPARE(knee.paths[1].to, 40);

    const MeasurementDefinition& mass = set.measurements[7];
    QCOMPARE(mass.kind(), MeasurementKind::Mass);
    QCOMPARE(mass.group, MeasurementGroup::Mass);
    QCOMPARE(std::get<MassDefinition>(mass.shape).density, 1012.5);
  }

  void roundTripsThroughTheWriter() {
    const MeasurementSet set =
        parseMeasurementSet(parseJson(allKinds, "measurements.json"), smallTemplate);
    QTemporaryDir dir;
    const std::filesystem::path file = dir.filePath("measurements.json").toStdString();
    writeMeasurementSetFile(file, set);
    const MeasurementSet back = readMeasurementSetFile(file, smallTemplate);
    QCOMPARE(back.landmarks, set.landmarks);
    QCOMPARE(back.parts.size(), set.parts.size());
    for (std::size_t i = 0; i < set.parts.size(); ++i) {
      QCOMPARE(back.parts[i].name, set.parts[i].name);
      QCOMPARE(back.parts[i].faces, set.parts[i].faces);
    }
    QCOMPARE(writeJson(measurementSetToJson(back)), writeJson(measurementSetToJson(set)));
    // The written file is deterministic, names landmarks and compresses parts to ranges.
    const std::string text = writeJson(measurementSetToJson(set));
    QVERIFY(text.find("\"torso\": [\n      [100, 155],\n      160\n    ]") != std::string::npos);
    QVERIFY(text.find("\"to\": 55") != std::string::npos);
    QVERIFY(text.find("\"normal_along\": [\"heel\", \"crown\"]") != std::string::npos);
    QVERIFY(text.find("\"density\": 1012.5") != std::string::npos);
  }

  void aSavedNormalReadsBackBitForBit() {
    // (0, 1, 3) / sqrt(10) divided by its norm again moves by an ulp: 0.31622776601683794
    // became 0.316227766016838, so each save and load changed the file.
    const std::string text = withMeasurement(
        R"({"name": "w", "kind": "circumference", "point": "crown", "normal": [0, 1, 3]})");
    const MeasurementSet once = parseMeasurementSet(parseJson(text, "m.json"), smallTemplate);
    const std::string written = writeJson(measurementSetToJson(once));
    const MeasurementSet twice = parseMeasurementSet(parseJson(written, "m.json"), smallTemplate);
    QCOMPARE(writeJson(measurementSetToJson(twice)), written);
    const Eigen::Vector3d normal =
        std::get<CircumferenceDefinition>(once.measurements[0].shape).normal;
    QCOMPARE(normal.norm(), 1.0);
    QVERIFY(std::abs(normal.z() - 3 / std::sqrt(10.0)) < 1e-15);
  }

  void writesUnnamedVerticesAsIndices() {
    MeasurementSet set;
    set.landmarks["a"] = 3;
    set.measurements.push_back(
        {"d", "D", MeasurementGroup::Lengths, "", EuclideanDefinition{3, 8}});
    const MeasurementSet back =
        parseMeasurementSet(parseJson(writeJson(measurementSetToJson(set)), "m.json"));
    QCOMPARE(std::get<EuclideanDefinition>(back.measurements[0].shape).from, 3);
    QCOMPARE(std::get<EuclideanDefinition>(back.measurements[0].shape).to, 8);
  }

  void indexRangesCompressAndExpand() {
    const std::vector<int> faces{0, 1, 2, 3, 5, 7, 8, 100};
    const JsonValue ranges = indexRangesToJson(faces);
    QCOMPARE(writeJson(ranges, JsonStyle::Compact), std::string("[[0,3],5,[7,8],100]"));
    const std::string source = "x";
    QCOMPARE(indexRangesFromJson(JsonNode(ranges, source), 101, 1000, "faces"), faces);
    QCOMPARE(writeJson(indexRangesToJson({}), JsonStyle::Compact), std::string("[]"));
  }

  void reportsTheOffendingEntry_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing landmark")
        << QString::fromStdString(withMeasurement(
               R"({"name": "s", "kind": "euclidean", "from": "crown", "to": "nose"})"))
        << "set/measurements.json:5: \"measurements[0].to\" refers to the landmark \"nose\", "
           "which is not defined";
    QTest::newRow("missing part")
        << QString::fromStdString(withMeasurement(
               R"({"name": "w", "kind": "circumference", "point": "left", "normal": [0, 1, 0],
                   "part": "hips"})"))
        << "set/measurements.json:6: \"measurements[0].part\" refers to the body part \"hips\", "
           "which is not defined";
    QTest::newRow("missing landmark in composite")
        << QString::fromStdString(withMeasurement(
               R"({"name": "k", "kind": "composite", "paths": [["crown", "heel"], ["heel", "knee"]]})"))
        << "set/measurements.json:5: \"measurements[0].paths[1][1]\" refers to the landmark "
           "\"knee\", which is not defined";
    QTest::newRow("vertex index out of range")
        << QString::fromStdString(withMeasurement(R"({"name": "s", "kind": "height", "top": 100})"))
        << "set/measurements.json:5: \"measurements[0].top\" is 100, out of range: needs 0 to 99 "
           "for the 100 vertices of the template";
    QTest::newRow("unknown kind")
        << QString::fromStdString(withMeasurement(R"({"name": "s", "kind": "volume"})"))
        << "set/measurements.json:5: \"measurements[0].kind\" must be one of euclidean, geodesic, "
           "circumference, composite, height, mass, not \"volume\"";
    QTest::newRow("missing kind")
        << QString::fromStdString(withMeasurement(R"({"name": "s"})"))
        << "set/measurements.json:5: \"measurements[0]\" is missing \"kind\"";
    QTest::newRow("missing name")
        << QString::fromStdString(withMeasurement(R"({"kind": "height", "top": "crown"})"))
        << "set/measurements.json:5: \"measurements[0]\" is missing \"name\"";
    QTest::newRow("misspelt key")
        << QString::fromStdString(withMeasurement(
               R"({"name": "s", "kind": "height", "top": "crown", "botom": "heel"})"))
        << "set/measurements.json:5: \"measurements[0].botom\" is not a known key here (known: "
           "name, label, group, ansur_column, kind, top, bottom)";
    QTest::newRow("two normals")
        << QString::fromStdString(withMeasurement(
               R"({"name": "w", "kind": "circumference", "point": "left", "normal": [0, 1, 0],
                   "normal_along": ["heel", "crown"]})"))
        << "set/measurements.json:5: \"measurements[0]\" needs exactly one of \"normal\" (a "
           "vector) and \"normal_along\" (two landmarks)";
    QTest::newRow("no normal")
        << QString::fromStdString(
               withMeasurement(R"({"name": "w", "kind": "circumference", "point": "left"})"))
        << "set/measurements.json:5: \"measurements[0]\" needs exactly one of \"normal\" (a "
           "vector) and \"normal_along\" (two landmarks)";
    QTest::newRow("zero normal")
        << QString::fromStdString(withMeasurement(
               R"({"name": "w", "kind": "circumference", "point": "left", "normal": [0, 0, 0]})"))
        << "set/measurements.json:5: \"measurements[0].normal\" must be a non-zero vector";
    QTest::newRow("short normal")
        << QString::fromStdString(withMeasurement(
               R"({"name": "w", "kind": "circumference", "point": "left", "normal": [0, 1]})"))
        << "set/measurements.json:5: \"measurements[0].normal\" must have 3 elements, not 2";
    QTest::newRow("degenerate normal axis")
        << QString::fromStdString(withMeasurement(
               R"({"name": "w", "kind": "circumference", "point": "left",
                   "normal_along": ["heel", 0]})"))
        << "set/measurements.json:6: \"measurements[0].normal_along\" must name two different "
           "vertices";
    QTest::newRow("empty composite") << QString::fromStdString(withMeasurement(
                                            R"({"name": "k", "kind": "composite", "paths": []})"))
                                     << "set/measurements.json:5: \"measurements[0].paths\" must "
                                        "have 1 to 10000 elements, not 0";
    QTest::newRow("bad group")
        << QString::fromStdString(withMeasurement(
               R"({"name": "s", "kind": "height", "top": "crown", "group": "weights"})"))
        << "set/measurements.json:5: \"measurements[0].group\" must be one of heights, lengths, "
           "circumferences, breadths, mass, not \"weights\"";
    // A density in g/cm^3 (1.01) instead of kg/m^3 is refused, not a body of a thousandth.
    QTest::newRow("density in another unit")
        << QString::fromStdString(withMeasurement(R"({"name": "m", "kind": "mass", "density": 1.01})"))
        << "set/measurements.json:5: \"measurements[0].density\" must be between 500 and 2000, "
           "not 1.01";
    QTest::newRow("mass without density")
        << QString::fromStdString(withMeasurement(R"({"name": "m", "kind": "mass"})"))
        << "set/measurements.json:5: \"measurements[0]\" is missing \"density\"";
    QTest::newRow("duplicate name")
        << QString::fromStdString(
               withMeasurement("{\"name\": \"s\", \"kind\": \"height\", \"top\": \"crown\"},\n"
                               "{\"name\": \"s\", \"kind\": \"height\", \"top\": \"heel\"}"))
        << "set/measurements.json:6: \"measurements[1].name\" repeats the measurement name \"s\"";
    QTest::newRow("landmark out of range")
        << R"({"format": "mensura-measurements", "version": 1,
               "landmarks": {"crown": 250}, "measurements": []})"
        << "set/measurements.json:2: \"landmarks.crown\" is 250, out of range: needs 0 to 99 for "
           "the 100 vertices of the template";
    QTest::newRow("negative landmark")
        << R"({"format": "mensura-measurements", "version": 1,
               "landmarks": {"crown": -1}, "measurements": []})"
        << "set/measurements.json:2: \"landmarks.crown\" is -1, out of range: needs 0 to 99 for "
           "the 100 vertices of the template";
    QTest::newRow("fractional landmark")
        << R"({"format": "mensura-measurements", "version": 1,
               "landmarks": {"crown": 1.5}, "measurements": []})"
        << "set/measurements.json:2: \"landmarks.crown\" must be an index (a non-negative "
           "integer), not 1.5";
    QTest::newRow("part face out of range")
        << R"({"format": "mensura-measurements", "version": 1,
               "parts": {"torso": [[0, 10], [190, 200]]}, "measurements": []})"
        << "set/measurements.json:2: \"parts.torso[1][1]\" is 200, out of range: needs 0 to 199 "
           "for the 200 faces of the template";
    QTest::newRow("reversed range") << R"({"format": "mensura-measurements", "version": 1,
               "parts": {"torso": [[10, 5]]}, "measurements": []})"
                                    << "set/measurements.json:2: \"parts.torso[0]\" is a range "
                                       "whose end comes before its start";
    QTest::newRow("empty part")
        << R"({"format": "mensura-measurements", "version": 1,
               "parts": {"torso": []}, "measurements": []})"
        << "set/measurements.json:2: \"parts.torso\" is a body part without faces";
    QTest::newRow("part entry not index")
        << R"({"format": "mensura-measurements", "version": 1,
               "parts": {"torso": ["a"]}, "measurements": []})"
        << "set/measurements.json:2: \"parts.torso[0]\" must be an index or a [first, last] "
           "range, not a string";
    QTest::newRow("wrong format")
        << R"({"format": "mensura-training-set", "version": 1, "measurements": []})"
        << "set/measurements.json:1: \"format\" must be \"mensura-measurements\", not "
           "\"mensura-training-set\"";
    QTest::newRow("future version")
        << R"({"format": "mensura-measurements", "version": 2, "measurements": []})"
        << "set/measurements.json:1: \"version\" is 2; this Mensura reads version 1";
    QTest::newRow("no measurements")
        << R"({"format": "mensura-measurements", "version": 1})"
        << "set/measurements.json:1: the document is missing \"measurements\"";
    QTest::newRow("unknown top-level key")
        << R"({"format": "mensura-measurements", "version": 1, "measurements": [], "up": "y"})"
        << "set/measurements.json:1: \"up\" is not a known key here (known: format, version, "
           "landmarks, parts, measurements)";
  }
  void reportsTheOffendingEntry() {
    QFETCH(QString, text);
    QFETCH(QString, message);
    QCOMPARE(parseError(text.toStdString()), message);
  }

  void withoutTopologyOnlyNamesAreChecked() {
    const std::string text = R"({"format": "mensura-measurements", "version": 1,
      "landmarks": {"crown": 250000}, "parts": {"p": [[0, 99999]]},
      "measurements": [{"name": "s", "kind": "height", "top": "crown"}]})";
    QCOMPARE(parseError(text, std::nullopt), QString());
    QVERIFY(parseError(text).contains("out of range"));
  }

  // Random byte edits of a valid file give a set or an InputError, never anything else.
  void survivesRandomlyCorruptedFiles() {
    const std::string original = allKinds;
    std::mt19937 random(5);
    int refused = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      const std::string text = test::randomlyEdited(original, random, "{}[]\",:0-9e.\x01\0"sv, '[');
      try {
        const MeasurementSet set = parseMeasurementSet(parseJson(text, "m.json"), smallTemplate);
        for (const BodyPart& part : set.parts)
          for (const int f : part.faces)
            QVERIFY(f >= 0 && f < smallTemplate.faceCount);
        for (const auto& [name, v] : set.landmarks)
          QVERIFY(v >= 0 && v < smallTemplate.vertexCount);
      } catch (const InputError&) {
        ++refused;
      }
    }
    QVERIFY(refused > 1000);
  }

  void refusesCountsPastTheLimits() {
    Limits limits;
    limits.maxLandmarks = 2;
    limits.maxMeasurements = 1;
    limits.maxBodyParts = 1;
    limits.maxFaces = 50;
    QCOMPARE(parseError(R"({"format": "mensura-measurements", "version": 1,
      "landmarks": {"a": 1, "b": 2, "c": 3}, "measurements": []})",
                        smallTemplate, limits),
             QString("set/measurements.json:2: \"landmarks\" has 3 landmarks, more than the limit "
                     "of 2"));
    QCOMPARE(parseError(R"({"format": "mensura-measurements", "version": 1,
      "landmarks": {"a": 1}, "measurements": [
        {"name": "s", "kind": "height", "top": "a"}, {"name": "t", "kind": "height", "top": "a"}]})",
                        smallTemplate, limits),
             QString("set/measurements.json:2: \"measurements\" has 2 measurements, more than the "
                     "limit of 1"));
    QCOMPARE(parseError(R"({"format": "mensura-measurements", "version": 1,
      "parts": {"a": [1], "b": [2]}, "measurements": []})",
                        smallTemplate, limits),
             QString("set/measurements.json:2: \"parts\" has 2 body parts, more than the limit of "
                     "1"));
    // Overlapping ranges cannot blow up memory: the expanded total is checked first.
    Limits partLimit;
    partLimit.maxFaces = 50;
    QCOMPARE(parseError(R"({"format": "mensura-measurements", "version": 1,
      "parts": {"a": [[0, 39], [0, 39]]}, "measurements": []})",
                        smallTemplate, partLimit),
             QString("set/measurements.json:2: \"parts.a[1]\" takes the face count past the limit "
                     "of 50"));
    QVERIFY(parseError(R"({"format": "mensura-measurements", "version": 1,
      "parts": {"a": [[0, 2000000000]]}, "measurements": []})",
                       std::nullopt)
                .contains("out of range"));
  }
};

QTEST_APPLESS_MAIN(MeasurementSetFileTest)
#include "MeasurementSetFileTest.moc"
