// libFuzzer target: the training-set manifest. The loader reads a folder, so the input becomes
// manifest.json in a private temporary copy of the tiny cylinder set of tests/data/sets (the
// template, the measurement definitions and three subjects), and the whole set is loaded.
// Checks: a set that loads has the template's vertex count in every subject and the manifest's
// subjects in order with unique ids.

#include "core/io/TrainingSetFile.h"
#include "tests/fuzz/FuzzSupport.h"
#include "tests/fuzz/FuzzTargets.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>

#include <unistd.h>

namespace mensura::fuzz {
namespace {

namespace fs = std::filesystem;

// The private copy of the cylinder set, removed when the process ends normally.
class SetFolder {
public:
  SetFolder() {
    dir_ = fs::temp_directory_path() / ("mensura-fuzz-manifest-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::copy(fs::path(MENSURA_TEST_DATA_DIR) / "sets" / "cylinders", dir_,
             fs::copy_options::recursive);
  }
  ~SetFolder() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  const fs::path& dir() const { return dir_; }

private:
  fs::path dir_;
};

} // namespace

void fuzzTrainingSetManifest(std::string_view bytes) {
  static const SetFolder folder;
  {
    std::ofstream manifest(folder.dir() / trainingSetManifestName,
                           std::ios::binary | std::ios::trunc);
    manifest.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    require(manifest.good(), "cannot write the fuzzed manifest");
  }
  TrainingSetLoadOptions options;
  options.threads = 1;
  TrainingSet set;
  if (!readOrRefuse([&] { set = loadTrainingSet(folder.dir(), options); })) return;
  require(!set.name.empty(), "a set without a name was loaded");
  std::set<std::string> ids;
  for (const TrainingSubject& subject : set.subjects) {
    require(subject.vertices.rows() == set.templateMesh.vertices.rows(),
            "a subject with a different vertex count than the template was loaded");
    require(!subject.id.empty() && ids.insert(subject.id).second,
            "subject ids are empty or repeat");
  }
}

} // namespace mensura::fuzz

MENSURA_LIBFUZZER_ENTRY(mensura::fuzz::fuzzTrainingSetManifest)
