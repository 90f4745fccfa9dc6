#include "core/io/TrainingSetFile.h"

#include "core/common/InputError.h"
#include "core/common/ParallelFor.h"
#include "core/io/AtomicFolder.h"
#include "core/io/Json.h"
#include "core/io/TemporaryPath.h"
#include "core/io/UniqueFileNames.h"
#include "core/io/MeasurementSetFile.h"
#include "core/measure/Measurer.h"

#include <algorithm>
#include <exception>
#include <set>
#include <stdexcept>

#include <sys/stat.h>

namespace mensura {
namespace {

namespace fs = std::filesystem;

// Runs task(i) for every subject i on the cores, progress reported on the calling thread;
// tasks after a failure are skipped, and the lowest failing subject's error is rethrown.
void forEachSubject(int count, int threads, const std::function<void(int)>& task,
                    const LoadProgress& progress, const CancellationToken& cancel) {
  ParallelOptions options;
  options.threads = threads;
  options.progress = progress;
  options.cancel = cancel;
  options.skipAfterFailure = true;
  parallelFor(count, task, options);
}

// ---------------------------------------------------------------------------------------------
// Manifest checks.

bool hasControlCharacter(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) { return (c >= 0 && c < 0x20) || c == 0x7f; });
}

// A path from the manifest, relative to the set's folder and never leaving it.
fs::path pathInside(const fs::path& dir, const JsonNode& node) {
  const std::string& text = node.asNonEmptyString();
  if (hasControlCharacter(text)) node.fail("contains a control character");
  if (text.find('\\') != std::string::npos)
    node.fail("uses '\\'; write paths with '/' (\"subjects/0001.ply\")");
  if (text.front() == '/' || (text.size() >= 2 && text[1] == ':'))
    node.fail("is an absolute path; paths must be relative to the set's folder");
  const fs::path relative(text);
  for (const fs::path& part : relative)
    if (part == "..") node.fail("climbs out of the set's folder with \"..\"");
  return dir / relative;
}

Eigen::Vector3d axisFromJson(const JsonNode& node) {
  const std::string& axis = node.asOneOf({"x", "y", "z", "-x", "-y", "-z"});
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[axis.back() - 'x'] = axis.front() == '-' ? -1.0 : 1.0;
  return v;
}

std::string axisName(const Eigen::Vector3d& v, const char* what) {
  for (int i = 0; i < 3; ++i)
    for (const double sign : {1.0, -1.0})
      if (v == sign * Eigen::Vector3d::Unit(i))
        return std::string(sign < 0 ? "-" : "") + static_cast<char>('x' + i);
  throw std::invalid_argument(std::string("training set: the ") + what +
                              " axis must be one of x, y, z, -x, -y, -z");
}

std::string metadataText(const JsonNode& value) {
  switch (value.type()) {
  case JsonValue::Type::String:
    return value.asString();
  case JsonValue::Type::Number:
    return writeJson(value.value(), JsonStyle::Compact);
  case JsonValue::Type::Bool:
    return value.asBool() ? "true" : "false";
  default:
    value.fail("must be a string, a number or a boolean");
  }
}

std::vector<TrainingSetManifest::Subject>
parseSubjects(const fs::path& dir, const JsonNode& subjects, const Limits& limits) {
  if (subjects.size() > limits.maxSubjects)
    subjects.fail("lists " + std::to_string(subjects.size()) +
                  " subjects, more than the limit of " + std::to_string(limits.maxSubjects));
  std::vector<TrainingSetManifest::Subject> entries;
  entries.reserve(subjects.size());
  std::map<std::string, std::size_t> ids;
  std::map<fs::path, std::size_t> meshes;
  for (const JsonNode& node : subjects.elements()) {
    node.allowOnly({"id", "mesh", "metadata"});
    TrainingSetManifest::Subject entry;
    const JsonNode mesh = node.get("mesh");
    entry.mesh = pathInside(dir, mesh);
    entry.id = node.has("id") ? node.get("id").asNonEmptyString()
                              : fs::path(mesh.asString()).stem().string();
    if (hasControlCharacter(entry.id))
      node.get("id").fail("contains a control character (a line break, a tab...); ids name "
                          "subjects in tables and file names");
    if (const auto it = ids.find(entry.id); it != ids.end())
      (node.has("id") ? node.get("id") : mesh)
          .fail("repeats the subject id \"" + entry.id + "\" of subjects[" +
                std::to_string(it->second) + "]");
    if (const auto it = meshes.find(entry.mesh.lexically_normal()); it != meshes.end())
      mesh.fail("is the mesh of subjects[" + std::to_string(it->second) + "] too");
    ids.emplace(entry.id, entries.size());
    meshes.emplace(entry.mesh.lexically_normal(), entries.size());
    if (const auto metadata = node.find("metadata"))
      for (const auto& [key, value] : metadata->members()) {
        if (key.empty()) value.fail("is a metadata entry without a name");
        entry.metadata[key] = metadataText(value);
      }
    entries.push_back(std::move(entry));
  }
  return entries;
}

} // namespace

TrainingSetManifest parseTrainingSetManifest(const JsonDocument& manifest, const fs::path& dir,
                                             const Limits& limits) {
  const JsonNode root = manifest.root();
  root.allowOnly({"format", "version", "name", "description", "units", "up", "front", "template",
                  "measurements", "subjects"});

  const JsonNode format = root.get("format");
  if (format.asString() != trainingSetFormatId)
    format.fail(std::string("must be \"") + trainingSetFormatId + "\", not \"" + format.asString() +
                "\"");
  const JsonNode version = root.get("version");
  if (version.asInt() != trainingSetFormatVersion)
    version.fail("is " + std::to_string(version.asInt()) + "; this Mensura reads version " +
                 std::to_string(trainingSetFormatVersion));
  const JsonNode units = root.get("units");
  if (units.asString() != "mm")
    units.fail("must be \"mm\", not \"" + units.asString() +
               "\": convert the meshes to millimetres (the unit of ANSUR and ISO 7250)");

  TrainingSetManifest result;
  result.name = root.get("name").asNonEmptyString();
  if (const auto description = root.find("description"))
    result.description = description->asString();
  result.up = axisFromJson(root.get("up"));
  const JsonNode front = root.get("front");
  result.front = axisFromJson(front);
  if (std::abs(result.up.dot(result.front)) > 0.5) front.fail("must be perpendicular to \"up\"");
  result.templateFile = pathInside(dir, root.get("template"));
  result.measurementsFile = pathInside(dir, root.get("measurements"));
  result.subjects = parseSubjects(dir, root.get("subjects"), limits);
  return result;
}

void requireTemplateTopology(const std::string& source, const TriangleMesh& subject,
                             const TriangleMesh& templateMesh, const std::string& templateName) {
  const std::string of = templateName.empty() ? "" : " (" + templateName + ")";
  if (subject.vertexCount() != templateMesh.vertexCount())
    throw InputError(source,
                     "has " + std::to_string(subject.vertexCount()) + " vertices, the template" +
                         of + " has " + std::to_string(templateMesh.vertexCount()) +
                         "; meshes of this set must have the template's vertices, in order");
  if (subject.faceCount() != templateMesh.faceCount())
    throw InputError(source, "has " + std::to_string(subject.faceCount()) + " faces, the template" +
                                 of + " has " + std::to_string(templateMesh.faceCount()) +
                                 "; meshes of this set must share the template's faces");
  if (subject.faces == templateMesh.faces) return;
  for (int f = 0; f < subject.faceCount(); ++f)
    if (subject.faces.row(f) != templateMesh.faces.row(f)) {
      const auto text = [](const Faces& faces, int row) {
        return "(" + std::to_string(faces(row, 0)) + ", " + std::to_string(faces(row, 1)) + ", " +
               std::to_string(faces(row, 2)) + ")";
      };
      throw InputError(source, "face " + std::to_string(f) + " is " + text(subject.faces, f) +
                                   ", the template" + of + " has " + text(templateMesh.faces, f) +
                                   "; meshes of this set must share the template's faces");
    }
}

TrainingSetManifest readTrainingSetManifest(const fs::path& dirOrManifest, const Limits& limits) {
  std::error_code ec;
  const bool isFile = fs::is_regular_file(dirOrManifest, ec);
  const fs::path dir = isFile ? dirOrManifest.parent_path() : dirOrManifest;
  const fs::path manifestFile = isFile ? dirOrManifest : dir / trainingSetManifestName;
  if (!isFile && !fs::is_directory(dir, ec))
    throw InputError(dir.string(), fs::exists(dir, ec)
                                       ? "is neither a training-set folder nor its manifest"
                                       : "folder not found");
  if (!fs::exists(manifestFile, ec))
    throw InputError(manifestFile.string(), "file not found; a training-set folder holds a "
                                            "manifest.json (see docs/training-set-format.md)");
  TrainingSetManifest manifest =
      parseTrainingSetManifest(readJsonFile(manifestFile, limits), dir, limits);
  manifest.manifestFile = manifestFile;
  return manifest;
}

namespace {

// Two manifest entries naming one file through a symlink or a hard link: the paths differ, so
// only the file system can tell (the same device and inode).
void requireOwnMeshFiles(const TrainingSetManifest& manifest) {
  std::map<std::pair<dev_t, ino_t>, std::size_t> seen;
  for (std::size_t i = 0; i < manifest.subjects.size(); ++i) {
    struct stat info {};
    const fs::path& mesh = manifest.subjects[i].mesh;
    if (::stat(mesh.c_str(), &info) != 0) continue; // missing: reading it will say so
    const auto [it, inserted] = seen.try_emplace({info.st_dev, info.st_ino}, i);
    if (!inserted)
      throw InputError(manifest.manifestFile.string(),
                       "subjects[" + std::to_string(i) + "] (" + mesh.string() +
                           ") is the same file as the mesh of subjects[" +
                           std::to_string(it->second) + "] (" +
                           manifest.subjects[it->second].mesh.string() +
                           "), through a link; each subject needs its own mesh file");
  }
}

} // namespace

TrainingSet loadTrainingSet(const fs::path& dirOrManifest, const TrainingSetLoadOptions& options) {
  const Limits& limits = options.limits;
  const TrainingSetManifest manifest = readTrainingSetManifest(dirOrManifest, limits);
  const fs::path& manifestFile = manifest.manifestFile;
  const fs::path& templateFile = manifest.templateFile;
  const fs::path& measurementsFile = manifest.measurementsFile;
  const auto& entries = manifest.subjects;

  TrainingSet set;
  set.name = manifest.name;
  set.source = manifestFile.string();
  MeshReadOptions meshOptions;
  meshOptions.limits = limits;
  set.templateMesh = readMesh(templateFile, meshOptions);
  set.measurementSet = readMeasurementSetFile(
      measurementsFile, TopologySize{set.templateMesh.vertexCount(), set.templateMesh.faceCount()},
      limits);
  set.measurementSet.up = manifest.up;
  set.measurementSet.front = manifest.front;
  try { // what only the topology can tell, e.g. a geodesic between unconnected vertices
    const Measurer check(set.templateMesh.faces, set.measurementSet);
  } catch (const std::invalid_argument& e) {
    throw InputError(measurementsFile.string(), e.what());
  }
  if (!options.loadSubjects) return set;
  // Both factors are bounded (maxSubjects, maxVertices), so the product fits in 64 bits.
  const auto templateVertices = static_cast<std::size_t>(set.templateMesh.vertices.rows());
  if (entries.size() * templateVertices > limits.maxSetVertices)
    throw InputError(manifestFile.string(),
                     "too large: " + std::to_string(entries.size()) + " subjects of " +
                         std::to_string(templateVertices) + " vertices, more than the limit of " +
                         std::to_string(limits.maxSetVertices) + " subject vertices in a set");

  requireOwnMeshFiles(manifest);

  // The template's faces are validated; a subject repeating them needs no second analysis.
  MeshReadOptions subjectOptions = meshOptions;
  subjectOptions.validatedFaces = &set.templateMesh.faces;

  set.subjects.resize(entries.size());
  forEachSubject(
      static_cast<int>(entries.size()), options.threads,
      [&](int i) {
        const TrainingSetManifest::Subject& entry = entries[static_cast<std::size_t>(i)];
        TriangleMesh mesh = readMesh(entry.mesh, subjectOptions);
        requireTemplateTopology(entry.mesh.string(), mesh, set.templateMesh,
                                templateFile.filename().string());
        TrainingSubject& subject = set.subjects[static_cast<std::size_t>(i)];
        subject.id = entry.id;
        subject.vertices = std::move(mesh.vertices);
        subject.metadata = entry.metadata;
      },
      options.progress, options.cancel);
  return set;
}

// ---------------------------------------------------------------------------------------------
// Writing

namespace {

// Metadata that reads as a JSON number is written as one ("31", not "\"31\"").
JsonValue metadataValue(const std::string& text) {
  if (text.empty() || text.size() > 32) return JsonValue(text);
  try {
    const JsonDocument doc = parseJson(text, "metadata");
    if (doc.value.isNumber() && writeJson(doc.value, JsonStyle::Compact) == text) return doc.value;
  } catch (const InputError&) {
  }
  return JsonValue(text);
}

} // namespace

void checkTrainingSetTarget(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "exists and is not a folder");
    // Only what a set folder holds may be replaced: nobody's other files go with it.
    const auto isMesh = [](const fs::path& p) {
      return p.extension() == ".ply" || p.extension() == ".obj";
    };
    const auto refuse = [&](const fs::path& other) {
      throw InputError(dir.string(),
                       "holds files that are not part of a training set (" + other.string() +
                           "); a set is written as a whole folder, which would replace them: "
                           "write it to a new or empty folder");
    };
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (temporaryOwner(name)) continue;
      if (name == trainingSetManifestName || name == "measurements.json" ||
          name == "template.ply" || name == "template.obj")
        continue;
      if (name != "subjects" || !it->is_directory()) refuse(it->path());
      for (fs::directory_iterator sub(it->path(), ec); !ec && sub != end; sub.increment(ec))
        if (!isMesh(sub->path()) && !temporaryOwner(sub->path().filename().string()))
          refuse(sub->path());
    }
    if (ec) throw InputError(dir.string(), "cannot be listed: " + ec.message());
  }
  AtomicFolder probe(dir); // can a folder be made beside it? (removed again at once)
}

void writeTrainingSet(const fs::path& dir, const TrainingSet& set,
                      const TrainingSetWriteOptions& options) {
  if (options.subjectFormat != MeshFormat::Ply && options.subjectFormat != MeshFormat::Obj)
    throw std::invalid_argument("training set: subjects are written as PLY or OBJ");
  if (set.name.empty()) throw std::invalid_argument("training set: the name is empty");
  const std::string upName = axisName(set.measurementSet.up, "up");
  const std::string frontName = axisName(set.measurementSet.front, "front");
  if (upName.back() == frontName.back())
    throw std::invalid_argument("training set: the up and front axes must differ");
  std::set<std::string> ids;
  for (const TrainingSubject& s : set.subjects) {
    if (s.id.empty()) throw std::invalid_argument("training set: a subject has an empty id");
    if (hasControlCharacter(s.id))
      throw std::invalid_argument("training set: a subject id contains a control character");
    if (!ids.insert(s.id).second)
      throw std::invalid_argument("training set: the subject id \"" + s.id + "\" repeats");
    if (s.vertices.rows() != set.templateMesh.vertices.rows())
      throw std::invalid_argument("training set: subject \"" + s.id + "\" has " +
                                  std::to_string(s.vertices.rows()) + " vertices, the template " +
                                  std::to_string(set.templateMesh.vertices.rows()));
  }
  const JsonValue measurements = measurementSetToJson(set.measurementSet);

  checkTrainingSetTarget(dir);
  AtomicFolder folder(dir);
  const fs::path& out = folder.path();
  std::error_code ec;
  fs::create_directories(out / "subjects", ec);
  if (ec) throw InputError(dir.string(), "cannot create the folder: " + ec.message());

  const std::string extension = options.subjectFormat == MeshFormat::Ply ? ".ply" : ".obj";
  MeshWriteOptions meshOptions;
  meshOptions.binary = options.binary;
  meshOptions.singlePrecision = options.singlePrecision;
  const std::string templateName = "template" + extension;
  writeMesh(out / templateName, set.templateMesh, meshOptions);
  writeJsonFile(out / "measurements.json", measurements);

  UniqueFileNames names;
  std::vector<std::string> files;
  for (const TrainingSubject& s : set.subjects)
    files.push_back("subjects/" + names.add(s.id) + extension);
  forEachSubject(
      static_cast<int>(set.subjects.size()), options.threads,
      [&](int i) {
        const TrainingSubject& subject = set.subjects[static_cast<std::size_t>(i)];
        writeMesh(out / files[static_cast<std::size_t>(i)],
                  TriangleMesh{subject.vertices, set.templateMesh.faces}, meshOptions);
      },
      options.progress, options.cancel);

  JsonValue manifest = JsonValue::object();
  manifest.set("format", trainingSetFormatId);
  manifest.set("version", trainingSetFormatVersion);
  manifest.set("name", set.name);
  manifest.set("units", "mm");
  manifest.set("up", upName);
  manifest.set("front", frontName);
  manifest.set("template", templateName);
  manifest.set("measurements", "measurements.json");
  JsonValue& subjects = manifest.set("subjects", JsonValue::array());
  for (std::size_t i = 0; i < set.subjects.size(); ++i) {
    JsonValue& entry = subjects.push(JsonValue::object());
    entry.set("id", set.subjects[i].id);
    entry.set("mesh", files[i]);
    if (set.subjects[i].metadata.empty()) continue;
    JsonValue& metadata = entry.set("metadata", JsonValue::object());
    for (const auto& [key, value] : set.subjects[i].metadata)
      metadata.set(key, metadataValue(value));
  }
  writeJsonFile(out / trainingSetManifestName, manifest);
  folder.commit();
}

} // namespace mensura
