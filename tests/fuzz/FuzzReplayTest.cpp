// Replays every seed file and every regression input (tests/fuzz/corpus/<target>/) through
// the fuzz targets without libFuzzer, in the normal build, so that defects found by fuzzing stay
// fixed under gcc and the asan preset too. The seed folders come from tests/fuzz/CMakeLists.txt.

#include "core/common/InputError.h"
#include "core/io/ModelFile.h"
#include "tests/fuzz/FuzzTargets.h"
#include "tests/fuzz/SeedModel.h"

#include <QtTest>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <typeinfo>
#include <vector>

using namespace mensura::fuzz;
namespace fs = std::filesystem;

namespace {

struct Target {
  const char* name; // as in tests/fuzz/CMakeLists.txt and corpus/<name>/
  void (*run)(std::string_view);
};

const Target targets[] = {{"obj", fuzzObj},           {"ply", fuzzPly},
                          {"off-stl", fuzzOffStl},    {"manifest", fuzzTrainingSetManifest},
                          {"json", fuzzJson},         {"csv", fuzzCsv},
                          {"model", fuzzModelFile}};

std::vector<fs::path> seedFolders(const std::string& target) {
  std::ifstream list(fs::path(MENSURA_FUZZ_SEED_LISTS) / (target + ".txt"));
  std::vector<fs::path> folders;
  for (std::string line; std::getline(list, line);)
    if (!line.empty()) folders.emplace_back(line);
  return folders;
}

std::vector<fs::path> filesUnder(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

class FuzzReplayTest : public QObject {
  Q_OBJECT

private slots:
  // Every target is listed in CMake with seed folders that exist.
  void everyTargetHasSeedFolders() {
    for (const Target& target : targets) {
      const std::vector<fs::path> folders = seedFolders(target.name);
      QVERIFY2(!folders.empty(), target.name);
      for (const fs::path& folder : folders)
        QVERIFY2(fs::is_directory(folder) || folder.parent_path() == MENSURA_FUZZ_CORPUS_DIR ||
                     folder.parent_path().filename() == "generated",
                 qPrintable(QString::fromStdString(folder.string())));
    }
  }

  // The generated seed of the model target (the fuzz build writes it to a file instead).
  void replayGeneratedModel() {
    try {
      fuzzModelFile(makeSeedModel());
    } catch (const std::exception& e) {
      QFAIL(qPrintable(QString("%1 escaped: %2").arg(typeid(e).name(), e.what())));
    }
  }

  // Found by fuzz-model: a 0 x 2^63 matrix passed the size check (no data to fit) and Eigen's
  // Matrix(0, negative) aborted. Made from the current seed, so it follows format changes.
  void modelWithAnEmptyMatrixOfHugeWidthIsRefused() {
    std::string bytes = makeSeedModel();
    const auto u64 = [&](std::size_t at) {
      std::uint64_t value;
      std::memcpy(&value, bytes.data() + at, sizeof value);
      return value;
    };
    std::size_t at = modelHeaderBytes;
    at += 8 + u64(at);                            // the name
    at += 16 + u64(at) * u64(at + 8) * 4;         // the template faces (int32)
    QCOMPARE(u64(at), std::uint64_t{3});          // the up axis: 3 x 1 doubles...
    const std::uint64_t hostile[2] = {0, std::uint64_t{1} << 63}; // ...becomes 0 x 2^63
    bytes.replace(at, 16 + 3 * 8, reinterpret_cast<const char*>(hostile), sizeof hostile);
    fixModelSizeAndChecksum(bytes);
    QString message;
    try {
      mensura::decodeModel(bytes, "m.mensura-model");
    } catch (const mensura::InputError& e) {
      message = e.what();
    }
    QCOMPARE(message, QString("m.mensura-model: is corrupt: a 0 x 9223372036854775808 matrix"));
    fuzzModelFile(bytes);
  }

  void replay_data() {
    QTest::addColumn<int>("target");
    QTest::addColumn<QString>("file");
    for (std::size_t t = 0; t < std::size(targets); ++t)
      for (const fs::path& folder : seedFolders(targets[t].name))
        for (const fs::path& file : filesUnder(folder))
          QTest::newRow(qPrintable(QString("%1: %2").arg(targets[t].name,
                                                         QString::fromStdString(file.string()))))
              << static_cast<int>(t) << QString::fromStdString(file.string());
  }

  // The target returns normally: the input is read and passes the checks, or is refused with
  // an InputError. A Defect or any other exception fails with its message.
  void replay() {
    QFETCH(int, target);
    QFETCH(QString, file);
    const std::string bytes = readBytes(file.toStdString());
    try {
      targets[target].run(bytes);
    } catch (const std::exception& e) {
      QFAIL(qPrintable(QString("%1 escaped: %2").arg(typeid(e).name(), e.what())));
    }
  }
};

QTEST_APPLESS_MAIN(FuzzReplayTest)
#include "FuzzReplayTest.moc"
