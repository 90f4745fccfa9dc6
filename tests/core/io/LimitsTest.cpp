// Every limit of core/common/Limits.h (documented in docs/limits.md), crossed with hostile
// input at the DEFAULT limits: the reader refuses with an InputError that names the file and
// the limit, before allocating for what the input announces. The inputs announce far more than
// any machine holds (10^12 vertices, 4 billion triangles, 10^7 subjects, 10^5 nesting levels),
// so a reader that trusted them would die of bad_alloc or the OOM killer instead of passing.

#include "core/common/InputError.h"
#include "core/common/Limits.h"
#include "core/io/CsvTable.h"
#include "core/io/FileBytes.h"
#include "core/io/Json.h"
#include "core/io/MeasurementSetFile.h"
#include "core/io/MeshFile.h"
#include "core/io/TrainingSetFile.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include <sys/resource.h>

using namespace mensura;
namespace fs = std::filesystem;

namespace {

const fs::path committedSet = fs::path(MENSURA_TEST_DATA_DIR) / "sets" / "cylinders";

// The message of the InputError that `read` throws, or "" if it throws none.
QString errorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

QString meshError(const std::string& bytes, MeshFormat format) {
  return errorOf([&] { readMeshBuffer(bytes, "in.mesh", format); });
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

// The peak resident memory of this process so far, in MiB.
long peakMiB() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

// A copy of the committed cylinder set whose manifest the test replaces.
class SetCopy {
public:
  SetCopy() {
    root_ = fs::path(dir_.path().toStdString());
    fs::copy(committedSet, dir(), fs::copy_options::recursive);
  }
  fs::path root() const { return root_; }
  fs::path dir() const { return root_ / "set"; }
  // The loader's message for a manifest with `subjects` as the subjects array and `extra`
  // replacing the template line, with the folder written as "SET".
  QString manifestError(const std::string& subjects,
                        const std::string& templateEntry = "\"template.obj\"") const {
    writeText(dir() / "manifest.json",
              "{\"format\": \"mensura-training-set\", \"version\": 1, \"name\": \"n\",\n"
              "\"units\": \"mm\", \"up\": \"y\", \"front\": \"z\",\n"
              "\"template\": " +
                  templateEntry + ", \"measurements\": \"measurements.json\",\n\"subjects\": " +
                  subjects + "}\n");
    return errorOf([&] { loadTrainingSet(dir()); })
        .replace(QString::fromStdString(dir().string()), "SET");
  }

private:
  QTemporaryDir dir_;
  fs::path root_;
};

std::string repeated(std::string_view piece, std::size_t count, std::string_view separator) {
  std::string out;
  out.reserve(count * (piece.size() + separator.size()));
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) out += separator;
    out += piece;
  }
  return out;
}

} // namespace

class LimitsTest : public QObject {
  Q_OBJECT

private slots:
  // The values docs/limits.md documents; a change here must change the page too.
  void defaultsAreTheDocumentedOnes() {
    QCOMPARE(defaultLimits.maxFileBytes, std::size_t{2} << 30);
    QCOMPARE(defaultLimits.maxVertices, std::size_t{5'000'000});
    QCOMPARE(defaultLimits.maxFaces, std::size_t{10'000'000});
    QCOMPARE(defaultLimits.maxSubjects, std::size_t{20'000});
    QCOMPARE(defaultLimits.maxSetVertices, std::size_t{250'000'000});
    QCOMPARE(defaultLimits.maxMeasurements, std::size_t{1'000});
    QCOMPARE(defaultLimits.maxLandmarks, std::size_t{10'000});
    QCOMPARE(defaultLimits.maxBodyParts, std::size_t{1'000});
    QCOMPARE(defaultLimits.maxJsonDepth, std::size_t{64});
    QCOMPARE(defaultLimits.maxJsonBytes, std::size_t{256} << 20);
    QCOMPARE(defaultLimits.maxJsonValues, std::size_t{2'000'000});
    QCOMPARE(defaultLimits.maxTableCells, std::size_t{10'000'000});
  }

  // ---- meshes: counts announced in a header are checked before anything is allocated ------

  void plyHeaderAnnouncingATrillionVertices() {
    const std::string header = "ply\nformat binary_little_endian 1.0\n"
                               "element vertex 1000000000000\n"
                               "property float x\nproperty float y\nproperty float z\n"
                               "element face 1\nproperty list uchar int vertex_indices\n"
                               "end_header\n";
    QCOMPARE(meshError(header, MeshFormat::Ply),
             QString("in.mesh:3: too large: 1000000000000 vertices, limit 5000000"));
    std::string ascii = header;
    ascii.replace(ascii.find("binary_little_endian"), 20, "ascii");
    QCOMPARE(meshError(ascii, MeshFormat::Ply),
             QString("in.mesh:3: too large: 1000000000000 vertices, limit 5000000"));
  }

  void plyHeaderAnnouncingMoreThanSixtyFourBits() {
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\n"
                               "property float x\nproperty float y\nproperty float z\n"
                               "element face 99999999999999999999999999\n"
                               "property list uchar int vertex_indices\nend_header\n";
    QCOMPARE(meshError(header, MeshFormat::Ply),
             QString("in.mesh:7: too large: element 'face' announces "
                     "99999999999999999999999999 instances"));
  }

  void plyHeaderAnnouncingTooManyFaces() {
    const std::string header = "ply\nformat binary_big_endian 1.0\nelement vertex 3\n"
                               "property float x\nproperty float y\nproperty float z\n"
                               "element face 10000001\n"
                               "property list uchar int vertex_indices\nend_header\n";
    QCOMPARE(meshError(header, MeshFormat::Ply),
             QString("in.mesh:7: too large: 10000001 faces, limit 10000000"));
  }

  void plyListAnnouncingBillionsOfCorners() {
    // One face whose corner list claims 2^32 - 1 entries: refused as truncated, not reserved.
    // The file holds the bytes of a triangle, so the header's size check passes it on.
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                      "property float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uint int vertex_indices\nend_header\n";
    ply += std::string(36, '\0');
    ply += std::string("\xff\xff\xff\xff", 4);
    ply += std::string(12, '\0');
    QVERIFY2(meshError(ply, MeshFormat::Ply).startsWith("in.mesh: truncated: the file ends inside "),
             qPrintable(meshError(ply, MeshFormat::Ply)));
  }

  void offAnnouncingATrillionVertices() {
    QCOMPARE(meshError("OFF\n1000000000000 1 0\n0 0 0\n", MeshFormat::Off),
             QString("in.mesh: too large: 1000000000000 vertices, limit 5000000"));
  }

  void binaryStlAnnouncingFourBillionTriangles() {
    std::string stl(84, '\0');
    std::memcpy(stl.data(), "binary header", 13);
    std::memcpy(stl.data() + 80, "\xff\xff\xff\xff", 4);
    QCOMPARE(meshError(stl, MeshFormat::Stl),
             QString("in.mesh: too large: 4294967295 faces, limit 10000000"));
  }

  void objPastTheVertexAndFaceLimits() {
    // The default limits need 5 million lines to cross; the same code with smaller limits.
    MeshReadOptions options;
    options.limits.maxVertices = 3;
    const std::string fourVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";
    QCOMPARE(errorOf([&] { readMeshBuffer(fourVertices, "in.obj", MeshFormat::Obj, options); }),
             QString("in.obj: too large: 4 vertices, limit 3"));
    options = {};
    options.limits.maxFaces = 1;
    const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    QCOMPARE(errorOf([&] { readMeshBuffer(quad, "in.obj", MeshFormat::Obj, options); }),
             QString("in.obj: too large: more than 1 faces, limit 1"));
  }

  void fileBytesPastTheLimit() {
    QTemporaryDir dir;
    const fs::path file = fs::path(dir.path().toStdString()) / "big.obj";
    writeText(file, std::string(1000, '#'));
    MeshReadOptions options;
    options.limits.maxFileBytes = 999;
    const QString message = errorOf([&] { readMeshContents(file, options); });
    QCOMPARE(message, QString::fromStdString(file.string()) +
                          ": too large: 1000 bytes, limit 999");
  }

  // ---- JSON -------------------------------------------------------------------------------

  void jsonNestedAHundredThousandLevelsDeep() {
    // Deep enough to overflow the stack of a recursive parser that did not count.
    for (const auto& [open, close] : {std::pair{"[", "]"}, std::pair{"{\"a\":", "}"}}) {
      const std::string text = repeated(open, 100'000, "") + "1" + repeated(close, 100'000, "");
      const QString message = errorOf([&] { parseJson(text, "in.json"); });
      QVERIFY2(message.startsWith("in.json:1: nests arrays and objects deeper than the limit of "
                                  "64 levels"),
               qPrintable(message));
    }
  }

  void manifestNestedAHundredThousandLevelsDeep() {
    const SetCopy set;
    const QString message = set.manifestError(repeated("[", 100'000, "") + repeated("]", 100'000, ""));
    QVERIFY2(message.startsWith("SET/manifest.json:4: nests arrays and objects deeper than the "
                                "limit of 64 levels"),
             qPrintable(message));
  }

  // ---- training sets ------------------------------------------------------------------------

  void manifestListingTenMillionSubjects() {
    // 10^7 entries in 30 MB of text. Refused when the parser reaches the JSON value limit,
    // before it has built a tree of ten million entries (~1 GB): the peak stays far below.
    const SetCopy set;
    const long before = peakMiB();
    std::string subjects = repeated("{}", 10'000'000, ",");
    subjects.insert(subjects.begin(), '[');
    subjects.push_back(']');
    const QString message = set.manifestError(subjects);
    QVERIFY2(message.startsWith("SET/manifest.json:4: has more than 2000000 values, the limit for "
                                "a JSON file (column "),
             qPrintable(message));
    QVERIFY2(peakMiB() - before < 400,
             qPrintable(QString("refusing took %1 MiB").arg(peakMiB() - before)));
  }

  void setPastTheSubjectVertexLimit() {
    // The default, 250 million subject vertices, needs 4,000 subjects of a 62,500-vertex
    // template; the same check with a limit just below the committed set's 3 x 62 vertices.
    // Refused after the template is read and before any subject is.
    const SetCopy set;
    TrainingSetLoadOptions options;
    options.limits.maxSetVertices = 3 * 62 - 1;
    fs::remove(set.dir() / "subjects" / "c1.ply"); // a loader that read subjects would say so
    QCOMPARE(errorOf([&] { loadTrainingSet(set.dir(), options); })
                 .replace(QString::fromStdString(set.dir().string()), "SET"),
             QString("SET/manifest.json: too large: 3 subjects of 62 vertices, more than the "
                     "limit of 185 subject vertices in a set"));
    options.limits.maxSetVertices = 3 * 62;
    fs::copy_file(committedSet / "subjects" / "c1.ply", set.dir() / "subjects" / "c1.ply");
    QCOMPARE(loadTrainingSet(set.dir(), options).subjects.size(), std::size_t{3});
  }

  void manifestPathsThatClimbOutOfTheFolder_data() {
    QTest::addColumn<QString>("entry");
    QTest::addColumn<QString>("reason");
    // outside.obj exists beside the set, so a loader that followed the path would find a mesh.
    QTest::newRow("..") << "\"../outside.obj\"" << "climbs out of the set's folder with \"..\"";
    QTest::newRow("down and up") << "\"subjects/../../outside.obj\""
                                 << "climbs out of the set's folder with \"..\"";
    QTest::newRow("dot first") << "\"./../outside.obj\""
                               << "climbs out of the set's folder with \"..\"";
    QTest::newRow("absolute") << "\"/tmp/outside.obj\""
                              << "is an absolute path; paths must be relative to the set's folder";
    QTest::newRow("double slash") << "\"//outside.obj\""
                                  << "is an absolute path; paths must be relative to the set's "
                                     "folder";
  }
  void manifestPathsThatClimbOutOfTheFolder() {
    QFETCH(QString, entry);
    QFETCH(QString, reason);
    const SetCopy set;
    fs::copy_file(set.dir() / "template.obj", set.root() / "outside.obj");
    QCOMPARE(set.manifestError("[]", entry.toStdString()),
             "SET/manifest.json:3: \"template\" " + reason);
    QCOMPARE(set.manifestError("[{\"mesh\": " + entry.toStdString() + "}]"),
             "SET/manifest.json:4: \"subjects[0].mesh\" " + reason);
  }

  void measurementFilePastItsCountLimits() {
    const std::string head = "{\"format\": \"mensura-measurements\", \"version\": 1,\n";
    const auto error = [](const std::string& text) {
      return errorOf([&] { parseMeasurementSet(parseJson(text, "m.json"), TopologySize{62, 120}); });
    };
    const std::string measurement = "{\"name\": \"m\", \"kind\": \"height\", \"top\": 0}";
    QCOMPARE(error(head + "\"measurements\": [" + repeated(measurement, 1001, ",") + "]}"),
             QString("m.json:2: \"measurements\" has 1001 measurements, more than the limit of "
                     "1000"));
    std::string landmarks;
    for (int i = 0; i < 10'001; ++i)
      landmarks += (i ? ",\"l" : "\"l") + std::to_string(i) + "\": 0";
    QCOMPARE(error(head + "\"landmarks\": {" + landmarks + "}, \"measurements\": []}"),
             QString("m.json:2: \"landmarks\" has 10001 landmarks, more than the limit of 10000"));
    std::string parts;
    for (int i = 0; i < 1001; ++i)
      parts += (i ? ",\"p" : "\"p") + std::to_string(i) + "\": [0]";
    QCOMPARE(error(head + "\"parts\": {" + parts + "}, \"measurements\": []}"),
             QString("m.json:2: \"parts\" has 1001 body parts, more than the limit of 1000"));
  }

  void bodyPartsExpandingPastTheFaceLimit() {
    // Without a template the face indices are only bounded by maxFaces: parts that together
    // expand to more are refused (each part is checked before it is expanded).
    const std::string text = "{\"format\": \"mensura-measurements\", \"version\": 1,\n"
                             "\"parts\": {\"a\": [[0, 5999999]], \"b\": [[0, 5999999]]},\n"
                             "\"measurements\": []}";
    QCOMPARE(errorOf([&] { parseMeasurementSet(parseJson(text, "m.json")); }),
             QString("m.json:2: \"parts.b\" takes the faces of all body parts past the limit of "
                     "10000000"));
  }

  // ---- CSV ----------------------------------------------------------------------------------

  void csvPastTheCellLimit() {
    // The default, 10^7 cells, takes 10 MB of commas to cross; the same code with a smaller
    // limit. A single record of that many cells is refused while it is read, not after.
    Limits limits;
    limits.maxTableCells = 6;
    QCOMPARE(errorOf([&] { CsvTable::parse("a,b\n1,2\n3,4\n5,6\n", "m.csv", limits); }),
             QString("m.csv:4: has more than 6 cells, the limit for a table"));
    QCOMPARE(errorOf([&] { CsvTable::parse(std::string(100, ','), "m.csv", limits); }),
             QString("m.csv:1: has more than 6 cells, the limit for a table"));
  }

  void jsonPastTheValueLimit() {
    Limits limits;
    limits.maxJsonValues = 6;
    QCOMPARE(errorOf([&] { parseJson("[1, 2, [3, 4]]", "in.json", limits); }), QString());
    QCOMPARE(errorOf([&] { parseJson("[1, 2, [3, 4],\n {}]", "in.json", limits); }),
             QString("in.json:2: has more than 6 values, the limit for a JSON file (column 2)"));
  }

  void csvPastTheByteLimit() {
    Limits limits;
    limits.maxFileBytes = 10;
    QCOMPARE(errorOf([&] { CsvTable::parse("stature\n1700\n1800\n", "m.csv", limits); }),
             QString("m.csv: too large: 18 bytes, limit 10"));
  }
};

QTEST_APPLESS_MAIN(LimitsTest)
#include "LimitsTest.moc"
