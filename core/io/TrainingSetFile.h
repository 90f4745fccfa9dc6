#pragma once
// The registered training-set folder ("CAESAR-style"), documented for users in
// docs/training-set-format.md:
//
//   my-set/
//     manifest.json        format id + version, name, units, up/front axes, file list, subjects
//     template.ply         the mesh whose faces every subject shares
//     measurements.json    landmarks, body parts and measurement definitions (MeasurementSetFile)
//     subjects/*.ply|obj   one mesh per subject, the template's vertices in the same order
//
// Loading checks everything a later stage would trip over and reports the FIRST offending file
// (in manifest order) and why, as an InputError: a manifest path that climbs out of the folder,
// counts past the Limits, units other than mm, a subject whose vertex count or faces differ from
// the template, a landmark or part index out of range, a measurement naming a missing landmark
// or part. Subjects load in parallel over the cores; the result does not depend on the thread
// count.

#include "core/common/Cancellation.h"
#include "core/common/Limits.h"
#include "core/io/Json.h"
#include "core/io/MeshFile.h"
#include "core/model/TrainingSet.h"

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mensura {

inline constexpr const char* trainingSetFormatId = "mensura-training-set";
inline constexpr int trainingSetFormatVersion = 1;
inline constexpr const char* trainingSetManifestName = "manifest.json";

// What manifest.json says, checked: paths resolved inside the folder, axes as unit vectors.
struct TrainingSetManifest {
  struct Subject {
    std::string id;
    std::filesystem::path mesh;
    std::map<std::string, std::string> metadata;
  };
  std::string name;
  std::string description;
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  Eigen::Vector3d front = Eigen::Vector3d::UnitZ();
  std::filesystem::path templateFile;
  std::filesystem::path measurementsFile;
  std::vector<Subject> subjects;
  std::filesystem::path manifestFile; // set by readTrainingSetManifest
};

// The manifest alone, without touching any other file (for a quick look, and for fuzzing).
// manifest: in, the parsed manifest.json; dir: in, the set's folder, to resolve paths against.
// Throws InputError for everything the manifest itself can get wrong (see the file comment).
TrainingSetManifest parseTrainingSetManifest(const JsonDocument& manifest,
                                             const std::filesystem::path& dir,
                                             const Limits& limits = defaultLimits);

// The manifest of a set folder (or the manifest file itself), read and checked.
// dirOrManifest: in, as loadTrainingSet takes it. Throws InputError as parseTrainingSetManifest
// does, and for a missing folder or manifest.
TrainingSetManifest readTrainingSetManifest(const std::filesystem::path& dirOrManifest,
                                            const Limits& limits = defaultLimits);

// Called with the number of subjects done so far and the total, always on the calling thread,
// with `done` increasing and a last call (total, total) on success.
using LoadProgress = std::function<void(int done, int total)>;

struct TrainingSetLoadOptions {
  Limits limits = defaultLimits;
  bool loadSubjects = true; // false: manifest, template and measurements only (subjects empty)
  int threads = 0;          // 0: one per core
  LoadProgress progress;    // optional
  CancellationToken cancel; // checked between subjects; a cancelled load throws Cancelled
};

// dir:     in, the set's folder, or its manifest.json
// options: in, see above
// Returns the set with measurementSet.up/front from the manifest and subjects in manifest order.
// Throws InputError (the first offending file and why) or Cancelled.
TrainingSet loadTrainingSet(const std::filesystem::path& dir,
                            const TrainingSetLoadOptions& options = {});

// Throws InputError(source, ...) unless `mesh` has the template's vertex count and exactly its
// faces, i.e. it is registered to the template. templateName: in, for the message ("template.ply").
void requireTemplateTopology(const std::string& source, const TriangleMesh& mesh,
                             const TriangleMesh& templateMesh, const std::string& templateName);

struct TrainingSetWriteOptions {
  MeshFormat subjectFormat = MeshFormat::Ply; // Ply or Obj, for the template and the subjects
  bool binary = true;                         // PLY only
  bool singlePrecision = false;               // PLY only: float coordinates (half the size)
  int threads = 0;                            // 0: one per core
  LoadProgress progress;                      // optional: subjects written so far
  CancellationToken cancel;
};

// Throws InputError unless writeTrainingSet can write a set to `dir`: a new folder (its parent
// is created), an empty one, or one that holds only a training set's files (manifest.json,
// template.*, measurements.json, subjects/ of meshes), which is replaced as a whole; and a
// folder can be made beside it (permission, disk, a file in the way). Generators call it first,
// so that a set is never made only to find that it cannot be written.
void checkTrainingSetTarget(const std::filesystem::path& dir);

// Writes `set` as a training-set folder that loadTrainingSet reads back, as a whole
// (AtomicFolder): into a temporary folder beside `dir` that then takes its place, so a kill or a
// full disk leaves the old set or the new one, never a mix. `dir` must pass
// checkTrainingSetTarget. Subject file names are made from the ids (unsafe characters replaced).
// Throws std::invalid_argument for a set that would not load (subject vertex counts, empty,
// repeated or control-character ids, up/front not ±x/±y/±z), InputError for a refused target
// or an OS error, Cancelled if cancelled.
void writeTrainingSet(const std::filesystem::path& dir, const TrainingSet& set,
                      const TrainingSetWriteOptions& options = {});

} // namespace mensura
