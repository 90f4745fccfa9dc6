#include "core/io/TrainingSetFile.h"

#include "CylinderSet.h"
#include "core/common/InputError.h"
#include "core/io/Json.h"
#include "core/io/MeasurementSetFile.h"
#include "core/io/MeshFile.h"
#include "core/measure/Measurer.h"
#include "tests/support/RandomEdits.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include <csignal>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace mensura;
using namespace std::literals;
using mensura::test::CylinderSet;
namespace fs = std::filesystem;

namespace {

const fs::path committedSet = fs::path(MENSURA_TEST_DATA_DIR) / "sets" / "cylinders";

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

// A copy of the committed set in a temporary folder, to break one thing at a time.
class SetCopy {
public:
  SetCopy() {
    root_ = fs::path(dir_.path().toStdString());
    fs::copy(committedSet, root_ / "set", fs::copy_options::recursive);
  }
  fs::path dir() const { return root_ / "set"; }
  fs::path file(const std::string& name) const { return dir() / name; }

  // Replaces the one occurrence of `from` in the file with `to`.
  void edit(const std::string& name, const std::string& from, const std::string& to) const {
    std::string text = readText(file(name));
    const std::size_t at = text.find(from);
    if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
      throw std::logic_error("edit: \"" + from + "\" is not in " + name + " exactly once");
    text.replace(at, from.size(), to);
    writeText(file(name), text);
  }

  // The message of the InputError loading throws, with the folder written as "SET".
  QString error(TrainingSetLoadOptions options = {}) const {
    try {
      loadTrainingSet(dir(), options);
    } catch (const InputError& e) {
      QString message = QString::fromStdString(e.what());
      return message.replace(QString::fromStdString(dir().string()), "SET");
    }
    return {};
  }

private:
  QTemporaryDir dir_;
  fs::path root_;
};

void compareSets(const TrainingSet& a, const TrainingSet& b) {
  QCOMPARE(a.name, b.name);
  QCOMPARE(a.templateMesh.vertices, b.templateMesh.vertices);
  QCOMPARE(a.templateMesh.faces, b.templateMesh.faces);
  QCOMPARE(a.measurementSet.up, b.measurementSet.up);
  QCOMPARE(a.measurementSet.front, b.measurementSet.front);
  QCOMPARE(writeJson(measurementSetToJson(a.measurementSet)),
           writeJson(measurementSetToJson(b.measurementSet)));
  QCOMPARE(a.subjects.size(), b.subjects.size());
  for (std::size_t i = 0; i < a.subjects.size(); ++i) {
    QCOMPARE(a.subjects[i].id, b.subjects[i].id);
    QCOMPARE(a.subjects[i].vertices, b.subjects[i].vertices);
    QCOMPARE(a.subjects[i].metadata, b.subjects[i].metadata);
  }
}

// A set of `count` perturbed cylinders, for the parallel-loading tests.
TrainingSet manyCylinders(int count) {
  TrainingSet set = CylinderSet::trainingSet();
  set.subjects.clear();
  for (int i = 0; i < count; ++i)
    set.subjects.push_back({std::string("s").append(std::to_string(i)),
                            CylinderSet::mesh(80.0 + i, 900.0 + 3 * i).vertices,
                            {{"index", std::to_string(i)}}});
  return set;
}

} // namespace

class TrainingSetFileTest : public QObject {
  Q_OBJECT
private slots:
  void loadsTheCommittedSet() {
    const TrainingSet set = loadTrainingSet(committedSet);
    QCOMPARE(set.name, std::string("Analytic cylinders"));
    QCOMPARE(set.templateMesh.vertexCount(), CylinderSet::vertexCount);
    QCOMPARE(set.templateMesh.faces, CylinderSet::mesh(1, 1).faces);
    QCOMPARE(set.measurementSet.up, Eigen::Vector3d(0, 1, 0));
    QCOMPARE(set.measurementSet.front, Eigen::Vector3d(0, 0, 1));
    QCOMPARE(set.measurementSet.measurements.size(), std::size_t{9});
    QCOMPARE(set.measurementSet.landmarks.at("top_centre"), CylinderSet::vertexCount - 1);
    QCOMPARE(set.subjects.size(), std::size_t{3});
    for (int i = 0; i < 3; ++i) {
      const CylinderSet::Subject& s = CylinderSet::subjects[i];
      QCOMPARE(set.subjects[i].id, std::string(s.id));
      QCOMPARE(set.subjects[i].vertices, CylinderSet::mesh(s.radius, s.height).vertices);
      QCOMPARE(set.subjects[i].metadata.at("sex"), std::string(s.sex));
      QCOMPARE(set.subjects[i].metadata.at("age"), std::to_string(s.age));
    }
  }

  // The committed set is what the CLI tests measure: check it is analytic.
  void committedSetMeasuresToTheAnalyticValues() {
    const TrainingSet set = loadTrainingSet(committedSet);
    const Measurer measurer(set.templateMesh.faces, set.measurementSet);
    for (int i = 0; i < 3; ++i) {
      const CylinderSet::Subject& s = CylinderSet::subjects[i];
      const auto expected = CylinderSet::expected(s.radius, s.height);
      const Eigen::VectorXd values = measurer.measureAll(set.subjects[i].vertices);
      for (int m = 0; m < measurer.count(); ++m) {
        const std::string& name = set.measurementSet.measurements[m].name;
        QVERIFY2(
            std::abs(values[m] - expected.at(name)) < 1e-9 * expected.at(name),
            (name + ": " + std::to_string(values[m]) + " vs " + std::to_string(expected.at(name)))
                .c_str());
      }
    }
  }

  void writeThenLoadRoundTripsExactly_data() {
    QTest::addColumn<int>("format");
    QTest::addColumn<bool>("binary");
    QTest::newRow("binary ply") << int(MeshFormat::Ply) << true;
    QTest::newRow("ascii ply") << int(MeshFormat::Ply) << false;
    QTest::newRow("obj") << int(MeshFormat::Obj) << false;
  }
  void writeThenLoadRoundTripsExactly() {
    QFETCH(int, format);
    QFETCH(bool, binary);
    QTemporaryDir dir;
    TrainingSet set = CylinderSet::trainingSet();
    set.subjects[1].metadata["note"] = "café, \"quoted\"";
    TrainingSetWriteOptions options;
    options.subjectFormat = static_cast<MeshFormat>(format);
    options.binary = binary;
    writeTrainingSet(dir.path().toStdString(), set, options);
    compareSets(loadTrainingSet(dir.path().toStdString()), set);
  }

  void writerMakesSafeUniqueFileNames() {
    QTemporaryDir dir;
    TrainingSet set = CylinderSet::trainingSet();
    set.subjects[0].id = "../../etc/passwd";
    set.subjects[1].id = "A b";
    set.subjects[2].id = "a_b";
    writeTrainingSet(dir.path().toStdString(), set);
    const JsonDocument manifest =
        readJsonFile(fs::path(dir.path().toStdString()) / "manifest.json");
    const auto& subjects = manifest.value.find("subjects")->asArray();
    QCOMPARE(subjects[0].find("mesh")->asString(), std::string("subjects/_.._.._etc_passwd.ply"));
    QCOMPARE(subjects[1].find("mesh")->asString(), std::string("subjects/A_b.ply"));
    QCOMPARE(subjects[2].find("mesh")->asString(), std::string("subjects/a_b-2.ply"));
    compareSets(loadTrainingSet(dir.path().toStdString()), set);
  }

  void writerRefusesSetsThatWouldNotLoad() {
    QTemporaryDir dir;
    TrainingSet set = CylinderSet::trainingSet();
    set.subjects[1].vertices = CylinderSet::mesh(1, 1).vertices.topRows(10);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             writeTrainingSet(dir.path().toStdString(), set));
    set = CylinderSet::trainingSet();
    set.subjects[2].id = set.subjects[0].id;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             writeTrainingSet(dir.path().toStdString(), set));
    set = CylinderSet::trainingSet();
    set.measurementSet.up = Eigen::Vector3d(1, 1, 0).normalized();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             writeTrainingSet(dir.path().toStdString(), set));
    QVERIFY(!fs::exists(fs::path(dir.path().toStdString()) / "manifest.json"));
  }

  void parsesTheManifestAlone() {
    const fs::path manifestFile = committedSet / "manifest.json";
    const TrainingSetManifest m =
        parseTrainingSetManifest(readJsonFile(manifestFile), committedSet);
    QCOMPARE(m.name, std::string("Analytic cylinders"));
    QVERIFY(m.description.find("12-sided prisms") != std::string::npos);
    QCOMPARE(m.up, Eigen::Vector3d(0, 1, 0));
    QCOMPARE(m.front, Eigen::Vector3d(0, 0, 1));
    QCOMPARE(m.templateFile, committedSet / "template.obj");
    QCOMPARE(m.measurementsFile, committedSet / "measurements.json");
    QCOMPARE(m.subjects.size(), std::size_t{3});
    QCOMPARE(m.subjects[2].id, std::string("c3"));
    QCOMPARE(m.subjects[2].mesh, committedSet / "subjects/c3.obj");
    QCOMPARE(m.subjects[2].metadata.at("age"), std::string("22"));
  }

  // Random byte edits of a valid manifest give a manifest or an InputError, never anything else.
  void survivesRandomlyCorruptedManifests() {
    const std::string original = readText(committedSet / "manifest.json");
    std::mt19937 random(11);
    int refused = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      const std::string text = test::randomlyEdited(original, random, "{}[]\",:0-e.\x01\0"sv, '{');
      try {
        parseTrainingSetManifest(parseJson(text, "manifest.json"), committedSet);
      } catch (const InputError&) {
        ++refused;
      }
    }
    QVERIFY(refused > 1000); // most edits break something, and each is reported
  }

  void acceptsTheManifestPathToo() {
    const TrainingSet set = loadTrainingSet(committedSet / "manifest.json");
    QCOMPARE(set.subjects.size(), std::size_t{3});
  }

  void canSkipTheSubjects() {
    TrainingSetLoadOptions options;
    options.loadSubjects = false;
    const TrainingSet set = loadTrainingSet(committedSet, options);
    QVERIFY(set.subjects.empty());
    QCOMPARE(set.templateMesh.faceCount(), CylinderSet::faceCount);
    QCOMPARE(set.measurementSet.measurements.size(), std::size_t{9});
  }

  void loadIsTheSameOnAnyThreadCount() {
    QTemporaryDir dir;
    const TrainingSet set = manyCylinders(40);
    writeTrainingSet(dir.path().toStdString(), set);
    for (const int threads : {1, 2, 7}) {
      TrainingSetLoadOptions options;
      options.threads = threads;
      compareSets(loadTrainingSet(dir.path().toStdString(), options), set);
    }
  }

  void reportsProgressOnTheCallingThread() {
    QTemporaryDir dir;
    writeTrainingSet(dir.path().toStdString(), manyCylinders(25));
    std::vector<std::pair<int, int>> calls;
    bool otherThread = false;
    const std::thread::id caller = std::this_thread::get_id();
    TrainingSetLoadOptions options;
    options.threads = 3;
    options.progress = [&](int done, int total) {
      otherThread |= std::this_thread::get_id() != caller;
      calls.emplace_back(done, total);
    };
    loadTrainingSet(dir.path().toStdString(), options);
    QVERIFY(!otherThread);
    QVERIFY(!calls.empty());
    QCOMPARE(calls.back(), std::make_pair(25, 25));
    for (std::size_t i = 1; i < calls.size(); ++i)
      QVERIFY(calls[i].first > calls[i - 1].first);
    for (const auto& c : calls)
      QCOMPARE(c.second, 25);
  }

  void writerReportsProgressToo() {
    QTemporaryDir dir;
    int last = -1;
    TrainingSetWriteOptions options;
    options.progress = [&](int done, int total) {
      QCOMPARE(total, 5);
      last = done;
    };
    writeTrainingSet(dir.path().toStdString(), manyCylinders(5), options);
    QCOMPARE(last, 5);
  }

  void cancels() {
    QTemporaryDir dir;
    writeTrainingSet(dir.path().toStdString(), manyCylinders(30));
    CancellationSource source;
    source.cancel();
    TrainingSetLoadOptions options;
    options.cancel = source.token();
    QVERIFY_THROWS_EXCEPTION(Cancelled, loadTrainingSet(dir.path().toStdString(), options));

    // Cancelled from the progress callback part-way through, as the GUI's Cancel button does.
    CancellationSource midway;
    TrainingSetLoadOptions later;
    later.threads = 2;
    later.cancel = midway.token();
    later.progress = [&](int done, int) {
      if (done >= 5) midway.cancel();
    };
    QVERIFY_THROWS_EXCEPTION(Cancelled, loadTrainingSet(dir.path().toStdString(), later));
  }

  // Every malformed set names the offending file and says why. "SET" is the set's folder.
  void reportsTheFirstOffendingFile_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("message");
    const QString manifest = "manifest.json";
    const QString measurements = "measurements.json";
    // The manifest.
    QTest::newRow("units m")
        << manifest << "\"units\": \"mm\""
        << "\"units\": \"m\""
        << "SET/manifest.json:6: \"units\" must be \"mm\", not \"m\": convert the meshes to "
           "millimetres (the unit of ANSUR and ISO 7250)";
    QTest::newRow("no units") << manifest << "\"units\": \"mm\","
                              << ""
                              << "SET/manifest.json:1: the document is missing \"units\"";
    QTest::newRow("bad up")
        << manifest << "\"up\": \"y\""
        << "\"up\": \"w\""
        << "SET/manifest.json:7: \"up\" must be one of x, y, z, -x, -y, -z, not \"w\"";
    QTest::newRow("front along up")
        << manifest << "\"front\": \"z\""
        << "\"front\": \"-y\""
        << "SET/manifest.json:8: \"front\" must be perpendicular to \"up\"";
    QTest::newRow("wrong format")
        << manifest << "\"format\": \"mensura-training-set\""
        << "\"format\": \"caesar\""
        << "SET/manifest.json:2: \"format\" must be \"mensura-training-set\", not \"caesar\"";
    QTest::newRow("future version") << manifest << "\"version\": 1"
                                    << "\"version\": 3"
                                    << "SET/manifest.json:3: \"version\" is 3; this Mensura reads "
                                       "version 1";
    QTest::newRow("misspelt key") << manifest << "\"template\""
                                  << "\"templat\""
                                  << "SET/manifest.json:9: \"templat\" is not a known key here "
                                     "(known: format, version, name, description, units, up, "
                                     "front, template, measurements, subjects)";
    QTest::newRow("syntax error") << manifest << "\"up\": \"y\","
                                  << "\"up\": \"y\""
                                  << "SET/manifest.json:8: expected ',' or '}' after an object "
                                     "member, found '\"' (column 3)";
    // Paths that climb out of the folder.
    QTest::newRow("dot dot") << manifest << "\"subjects/c2.ply\""
                             << "\"subjects/../../c2.ply\""
                             << "SET/manifest.json:22: \"subjects[1].mesh\" climbs out of the "
                                "set's folder with \"..\"";
    QTest::newRow("absolute")
        << manifest << "\"template.obj\""
        << "\"/etc/passwd\""
        << "SET/manifest.json:9: \"template\" is an absolute path; paths must "
           "be relative to the set's folder";
    QTest::newRow("drive letter") << manifest << "\"measurements.json\""
                                  << "\"C:/m.json\""
                                  << "SET/manifest.json:10: \"measurements\" is an absolute path; "
                                     "paths must be relative to the set's folder";
    QTest::newRow("backslash")
        << manifest << "\"subjects/c3.obj\""
        << "\"subjects\\\\c3.obj\""
        << "SET/manifest.json:30: \"subjects[2].mesh\" uses '\\'; write paths "
           "with '/' (\"subjects/0001.ply\")";
    QTest::newRow("nul byte") << manifest << "\"subjects/c3.obj\""
                              << "\"subjects/c3.obj\\u0000.x\""
                              << "SET/manifest.json:30: \"subjects[2].mesh\" contains a control "
                                 "character";
    // Subjects.
    QTest::newRow("duplicate id") << manifest << "\"id\": \"c3\""
                                  << "\"id\": \"c1\""
                                  << "SET/manifest.json:29: \"subjects[2].id\" repeats the subject "
                                     "id \"c1\" of subjects[0]";
    QTest::newRow("same mesh twice") << manifest << "\"subjects/c3.obj\""
                                     << "\"subjects/c1.ply\""
                                     << "SET/manifest.json:30: \"subjects[2].mesh\" is the mesh of "
                                        "subjects[0] too";
    QTest::newRow("missing subject file") << manifest << "\"subjects/c2.ply\""
                                          << "\"subjects/c9.ply\""
                                          << "SET/subjects/c9.ply: file not found";
    QTest::newRow("metadata not scalar") << manifest << "\"age\": 45"
                                         << "\"age\": [45]"
                                         << "SET/manifest.json:25: \"subjects[1].metadata.age\" "
                                            "must be a string, a number or a boolean";
    // Measurements and landmarks.
    QTest::newRow("landmark out of range")
        << measurements << "\"top_centre\": 61"
        << "\"top_centre\": 62"
        << "SET/measurements.json:12: \"landmarks.top_centre\" is 62, out of range: needs 0 to 61 "
           "for the 62 vertices of the template";
    QTest::newRow("part face out of range")
        << measurements << "[108, 119]"
        << "[108, 120]"
        << "SET/measurements.json:20: \"parts.caps[1][1]\" is 120, out of range: needs 0 to 119 "
           "for the 120 faces of the template";
    QTest::newRow("missing landmark")
        << measurements << "\"from\": \"base_0\""
        << "\"from\": \"nose\""
        << "SET/measurements.json:53: \"measurements[3].from\" refers to the landmark \"nose\", "
           "which is not defined";
    QTest::newRow("missing part")
        << measurements << "\"part\": \"side\""
        << "\"part\": \"torso\""
        << "SET/measurements.json:71: \"measurements[5].part\" refers to the body part \"torso\", "
           "which is not defined";
    QTest::newRow("missing measurements file") << manifest << "\"measurements.json\""
                                               << "\"definitions.json\""
                                               << "SET/definitions.json: file not found";
    QTest::newRow("missing template") << manifest << "\"template.obj\""
                                      << "\"template.ply\""
                                      << "SET/template.ply: file not found";
  }
  void reportsTheFirstOffendingFile() {
    QFETCH(QString, file);
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, message);
    const SetCopy set;
    set.edit(file.toStdString(), from.toStdString(), to.toStdString());
    QCOMPARE(set.error(), message);
  }

  void refusesASubjectWithAnotherVertexCount() {
    const SetCopy set;
    TriangleMesh bigger = CylinderSet::mesh(120.0, 1200.0);
    bigger.vertices.conservativeResize(bigger.vertices.rows() + 1, 3);
    bigger.vertices.row(bigger.vertices.rows() - 1) << 0, 500, 0; // unused vertex
    writeMesh(set.file("subjects/c2.ply"), bigger);
    QCOMPARE(set.error(), QString("SET/subjects/c2.ply: has 63 vertices, the template "
                                  "(template.obj) has 62; meshes of this set must have the "
                                  "template's vertices, in order"));
  }

  void refusesASubjectWithOtherFaces() {
    const SetCopy set;
    TriangleMesh fewer = CylinderSet::mesh(80.0, 900.0);
    fewer.faces.conservativeResize(fewer.faces.rows() - 12, 3); // no top cap
    writeMesh(set.file("subjects/c3.obj"), fewer);
    QCOMPARE(set.error(), QString("SET/subjects/c3.obj: has 108 faces, the template (template.obj) "
                                  "has 120; meshes of this set must share the template's faces"));

    TriangleMesh rotated = CylinderSet::mesh(80.0, 900.0);
    const Eigen::RowVector3i f = rotated.faces.row(40);
    rotated.faces.row(40) << f[1], f[2], f[0]; // same triangle, another first corner
    writeMesh(set.file("subjects/c3.obj"), rotated);
    QVERIFY(set.error().startsWith("SET/subjects/c3.obj: face 40 is ("));
    QVERIFY(set.error().endsWith("; meshes of this set must share the template's faces"));
  }

  void reportsTheFirstBadSubjectInManifestOrder() {
    const SetCopy set;
    TriangleMesh small = CylinderSet::mesh(1, 1);
    small.vertices.conservativeResize(small.vertices.rows() + 1, 3);
    small.vertices.row(small.vertices.rows() - 1) << 0, 0.5, 0;
    writeMesh(set.file("subjects/c2.ply"), small);
    writeText(set.file("subjects/c3.obj"), "garbage\n");
    for (int run = 0; run < 5; ++run)
      for (const int threads : {1, 2, 3}) {
        TrainingSetLoadOptions options;
        options.threads = threads;
        QVERIFY(set.error(options).startsWith("SET/subjects/c2.ply: has 63 vertices"));
      }
    // A subject mesh that is broken in itself: the mesh reader's error, naming the file.
    writeMesh(set.file("subjects/c2.ply"), CylinderSet::mesh(120.0, 1200.0));
    QVERIFY(set.error().startsWith("SET/subjects/c3.obj:1: "));
  }

  void refusesHugeCountsAndDeepNesting() {
    const SetCopy set;
    Limits limits;
    limits.maxSubjects = 2;
    TrainingSetLoadOptions options;
    options.limits = limits;
    QCOMPARE(set.error(options), QString("SET/manifest.json:11: \"subjects\" lists 3 subjects, "
                                         "more than the limit of 2"));

    Limits vertices;
    vertices.maxVertices = 50;
    options.limits = vertices;
    QVERIFY(set.error(options).startsWith("SET/template.obj"));
    QVERIFY(set.error(options).contains("50"));

    Limits bytes;
    bytes.maxJsonBytes = 100;
    options.limits = bytes;
    QVERIFY(set.error(options).startsWith("SET/manifest.json: too large: "));
    QVERIFY(set.error(options).endsWith(" bytes, limit 100"));

    // A metadata value nested 100 levels deep: refused by the parser, before any check.
    set.edit("manifest.json", "\"age\": 45",
             "\"age\": " + std::string(100, '[') + std::string(100, ']'));
    QCOMPARE(set.error(), QString("SET/manifest.json:25: nests arrays and objects deeper than the "
                                  "limit of 64 levels (column 76)"));
  }

  // A set is written as a whole: killed part-way or out of disk, the old set stays, complete and
  // alone, and the killed writer's leftovers go with the next write beside it.
  void writingReplacesASetAsAWhole() {
    QTemporaryDir dir;
    const fs::path target = fs::path(dir.path().toStdString()) / "set";
    const TrainingSet old = manyCylinders(6);
    writeTrainingSet(target, old);
    TrainingSet next = manyCylinders(6);
    for (TrainingSubject& s : next.subjects)
      s.vertices *= 1.5;

    const pid_t killed = ::fork();
    if (killed == 0) {
      TrainingSetWriteOptions options;
      options.threads = 1;
      options.progress = [](int done, int) {
        if (done >= 3) ::kill(::getpid(), SIGKILL); // 3 of 6 subjects written
      };
      try {
        writeTrainingSet(target, next, options);
      } catch (...) {
      }
      ::_exit(3);
    }
    int status = 0;
    ::waitpid(killed, &status, 0);
    QVERIFY(WIFSIGNALED(status));
    compareSets(loadTrainingSet(target), old);
    std::vector<fs::path> left;
    for (const auto& entry : fs::directory_iterator(target.parent_path()))
      if (entry.path() != target) left.push_back(entry.path());
    QCOMPARE(left.size(), std::size_t{1}); // the killed writer's temporary folder
    QVERIFY(left.front().filename().string().starts_with(".set.tmp-" + std::to_string(killed)));

    const pid_t full = ::fork();
    if (full == 0) {
      std::signal(SIGXFSZ, SIG_IGN); // the write fails with EFBIG, as on a full disk
      const rlimit limit{2000, 2000};
      ::setrlimit(RLIMIT_FSIZE, &limit);
      try {
        writeTrainingSet(target, next);
      } catch (const InputError&) {
        ::_exit(0);
      } catch (...) {
      }
      ::_exit(1);
    }
    ::waitpid(full, &status, 0);
    QVERIFY(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    compareSets(loadTrainingSet(target), old);

    writeTrainingSet(target, next);
    compareSets(loadTrainingSet(target), next);
    QVERIFY(!fs::exists(left.front()));
    std::vector<fs::path> after;
    for (const auto& entry : fs::directory_iterator(target.parent_path()))
      after.push_back(entry.path());
    QCOMPARE(after, std::vector<fs::path>{target});
  }

  // A folder holding anything but a set is not replaced: nobody's files go with it.
  void refusesToReplaceAFolderOfOtherFiles() {
    QTemporaryDir dir;
    const fs::path target = fs::path(dir.path().toStdString()) / "mine";
    fs::create_directories(target / "subjects");
    writeText(target / "notes.txt", "mine");
    try {
      writeTrainingSet(target, CylinderSet::trainingSet());
      QFAIL("no error");
    } catch (const InputError& e) {
      QVERIFY2(QString(e.what()).contains("holds files that are not part of a training set"),
               e.what());
      QVERIFY2(QString(e.what()).contains("notes.txt"), e.what());
    }
    QCOMPARE(readText(target / "notes.txt"), std::string("mine"));
    fs::remove(target / "notes.txt");
    writeText(target / "subjects" / "notes.txt", "mine too");
    QVERIFY_THROWS_EXCEPTION(InputError, checkTrainingSetTarget(target));
    fs::remove(target / "subjects" / "notes.txt");
    checkTrainingSetTarget(target); // an empty set folder is fine
    writeText(fs::path(dir.path().toStdString()) / "a-file", "x");
    QVERIFY_THROWS_EXCEPTION(InputError, checkTrainingSetTarget(
                                             fs::path(dir.path().toStdString()) / "a-file"));
  }

  // Two manifest entries for one file through a link, and ids with control characters.
  void refusesSharedMeshesAndControlCharacterIds() {
    const SetCopy linked;
    fs::remove(linked.file("subjects/c2.ply"));
    fs::create_symlink("c1.ply", linked.file("subjects/c2.ply"));
    QCOMPARE(linked.error(),
             QString("SET/manifest.json: subjects[1] (SET/subjects/c2.ply) is the same file as the "
                     "mesh of subjects[0] (SET/subjects/c1.ply), through a link; each subject "
                     "needs its own mesh file"));
    const SetCopy newline;
    newline.edit("manifest.json", "\"id\": \"c1\"", "\"id\": \"c\\n1\"");
    QVERIFY2(newline.error().contains("\"subjects[0].id\" contains a control character"),
             qPrintable(newline.error()));
    TrainingSet set = CylinderSet::trainingSet();
    set.subjects[0].id = "a\tb";
    QTemporaryDir dir;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             writeTrainingSet(fs::path(dir.path().toStdString()) / "s", set));
  }

  void knowsWhereItCameFrom() {
    const TrainingSet set = loadTrainingSet(committedSet);
    QCOMPARE(set.source, (committedSet / "manifest.json").string());
    const TrainingSetManifest manifest = readTrainingSetManifest(committedSet);
    QCOMPARE(manifest.manifestFile, committedSet / "manifest.json");
    QCOMPARE(manifest.subjects.at(2).mesh, committedSet / "subjects/c3.obj");
  }

  void refusesAFolderWithoutManifest() {
    QTemporaryDir dir;
    const SetCopy set;
    try {
      loadTrainingSet(dir.path().toStdString());
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.source(), (fs::path(dir.path().toStdString()) / "manifest.json").string());
      QVERIFY(e.reason().find("file not found; a training-set folder holds") == 0);
    }
    try {
      loadTrainingSet(fs::path(dir.path().toStdString()) / "absent");
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(e.reason(), std::string("folder not found"));
    }
  }
};

QTEST_APPLESS_MAIN(TrainingSetFileTest)
#include "TrainingSetFileTest.moc"
