#include "core/io/ModelFile.h"

#include "core/common/InputError.h"
#include "core/io/AtomicFile.h"
#include "core/io/FileBytes.h"
#include "core/io/Json.h"
#include "core/io/MeasurementSetFile.h"
#include "core/measure/Measurer.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace mensura {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the model format is little-endian; add byte swapping for this platform");

constexpr std::size_t headerBytes = 8 + 4 + 4 + 8;
constexpr std::size_t trailerBytes = 4;

// ---- writing --------------------------------------------------------------------------------

// Forwards bytes to a stream and keeps the running CRC-32 of everything written.
class ChecksummedWriter {
public:
  explicit ChecksummedWriter(std::ostream& out) : out_(out) {}
  void bytes(const void* data, std::size_t size) {
    crc_ = crc32_z(crc_, static_cast<const Bytef*>(data), size);
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  template <typename T> void scalar(T value) { bytes(&value, sizeof value); }
  void text(const std::string& s) {
    scalar<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  template <typename Matrix> void matrix(const Matrix& m) {
    scalar<std::uint64_t>(static_cast<std::uint64_t>(m.rows()));
    scalar<std::uint64_t>(static_cast<std::uint64_t>(m.cols()));
    bytes(m.data(), static_cast<std::size_t>(m.size()) * sizeof(typename Matrix::Scalar));
  }
  std::uint32_t crc() const { return static_cast<std::uint32_t>(crc_); }

private:
  std::ostream& out_;
  uLong crc_ = crc32_z(0L, Z_NULL, 0);
};

// Adds up the bytes a payload takes, with the writer's interface.
class PayloadSizer {
public:
  std::uint64_t total = 0;
  template <typename T> void scalar(T) { total += sizeof(T); }
  void text(const std::string& s) { total += 8 + s.size(); }
  template <typename Matrix> void matrix(const Matrix& m) {
    total += 16 + static_cast<std::uint64_t>(m.size()) * sizeof(typename Matrix::Scalar);
  }
};

template <typename Writer>
void writePayload(Writer& w, const Model& model, const std::string& setJson) {
  w.text(model.name);
  w.matrix(model.faces);
  w.matrix(Eigen::MatrixXd(model.measurementSet.up));
  w.matrix(Eigen::MatrixXd(model.measurementSet.front));
  w.text(setJson);
  w.matrix(model.shapeSpace.mean);
  w.matrix(model.shapeSpace.basis);
  w.matrix(model.shapeSpace.sd);
  w.matrix(model.featureAnalysis.coefficients);
  w.scalar(model.featureAnalysis.ridge);
  w.matrix(model.featureAnalysis.componentRidges);
  w.matrix(model.measurementStatistics.mean);
  w.matrix(model.measurementStatistics.covariance);
  w.matrix(model.measurementStatistics.min);
  w.matrix(model.measurementStatistics.max);
  w.matrix(model.trainingMeasurements);
  w.text(model.sex);
  w.matrix(model.plausibility.roughness);
  w.scalar(std::int32_t(model.plausibility.leadingComponents));
  w.matrix(model.plausibility.leadingMahalanobis);
  w.matrix(model.plausibility.vertexBend);
}

void writeModelTo(std::ostream& out, const Model& model) {
  checkModel(model);
  const std::string setJson = writeJson(measurementSetToJson(model.measurementSet),
                                        JsonStyle::Compact);
  PayloadSizer sizer;
  writePayload(sizer, model, setJson);

  ChecksummedWriter w(out);
  w.bytes(modelFileMagic, sizeof modelFileMagic);
  w.scalar<std::uint32_t>(modelFormatVersion);
  w.scalar<std::uint32_t>(0);
  w.scalar<std::uint64_t>(sizer.total);
  writePayload(w, model, setJson);
  const std::uint32_t crc = w.crc();
  out.write(reinterpret_cast<const char*>(&crc), sizeof crc);
}

// ---- reading --------------------------------------------------------------------------------

// Where the bytes come from: a file (read twice: once for the checksum, once to parse, so a
// corrupt file is named as such before any of it is interpreted) or memory.
class ByteSource {
public:
  virtual ~ByteSource() = default;
  virtual std::uint64_t size() const = 0;
  virtual void seek(std::uint64_t offset) = 0;
  virtual void read(char* data, std::size_t count) = 0; // the caller checks bounds first
};

class MemorySource : public ByteSource {
public:
  explicit MemorySource(std::string_view bytes) : bytes_(bytes) {}
  std::uint64_t size() const override { return bytes_.size(); }
  void seek(std::uint64_t offset) override { at_ = static_cast<std::size_t>(offset); }
  void read(char* data, std::size_t count) override {
    if (count == 0) return; // an empty matrix has no data pointer, and memcpy needs one
    std::memcpy(data, bytes_.data() + at_, count);
    at_ += count;
  }

private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

class FileSource : public ByteSource {
public:
  explicit FileSource(const std::filesystem::path& path) : file_(path) {}
  std::uint64_t size() const override { return file_.size(); }
  void seek(std::uint64_t offset) override { at_ = offset; }
  void read(char* data, std::size_t count) override {
    while (count > 0) {
      const ssize_t n = ::pread(file_.descriptor(), data, count, static_cast<off_t>(at_));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw std::runtime_error("the file changed while it was being read");
      data += n;
      count -= static_cast<std::size_t>(n);
      at_ += static_cast<std::uint64_t>(n);
    }
  }

private:
  ReadableFile file_;
  std::uint64_t at_ = 0;
};

class Parser {
public:
  Parser(ByteSource& source, std::string name) : source_(source), name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& reason) const { throw InputError(name_, reason); }

  Model parse(const Limits& limits) {
    const std::uint64_t total = source_.size();
    if (total > limits.maxFileBytes)
      fail("too large: " + std::to_string(total) + " bytes, limit " +
           std::to_string(limits.maxFileBytes));
    if (total < sizeof modelFileMagic) fail("is not a Mensura model (too short)");
    char magic[sizeof modelFileMagic];
    raw(magic, sizeof magic);
    if (std::memcmp(magic, modelFileMagic, sizeof magic) != 0)
      fail("is not a Mensura model (bad magic bytes)");
    if (total < headerBytes + trailerBytes) fail("is truncated (no complete header)");
    const auto version = scalar<std::uint32_t>();
    if (version != modelFormatVersion)
      fail("was written in model format version " + std::to_string(version) +
           "; this Mensura reads version " + std::to_string(modelFormatVersion) +
           " (retrain the model with this version: mensura-cli train)");
    scalar<std::uint32_t>(); // reserved
    const auto payload = scalar<std::uint64_t>();
    const std::uint64_t expected = total - headerBytes - trailerBytes;
    if (payload > expected)
      fail("is truncated: " + std::to_string(total) + " bytes, the header announces " +
           std::to_string(payload + headerBytes + trailerBytes));
    if (payload < expected)
      fail("has " + std::to_string(expected - payload) + " unexpected bytes after the payload");
    checkChecksum(total);

    source_.seek(headerBytes);
    end_ = headerBytes + payload;
    at_ = headerBytes;
    Model model;
    model.name = text();
    model.faces = matrix<Faces>();
    const Eigen::MatrixXd up = matrix<Eigen::MatrixXd>();
    const Eigen::MatrixXd front = matrix<Eigen::MatrixXd>();
    const std::string setJson = text();
    model.shapeSpace.mean = matrix<Eigen::VectorXd>();
    model.shapeSpace.basis = matrix<Eigen::MatrixXd>();
    model.shapeSpace.sd = matrix<Eigen::VectorXd>();
    model.featureAnalysis.coefficients = matrix<Eigen::MatrixXd>();
    model.featureAnalysis.ridge = scalar<double>();
    model.featureAnalysis.componentRidges = matrix<Eigen::VectorXd>();
    model.measurementStatistics.mean = matrix<Eigen::VectorXd>();
    model.measurementStatistics.covariance = matrix<Eigen::MatrixXd>();
    model.measurementStatistics.min = matrix<Eigen::VectorXd>();
    model.measurementStatistics.max = matrix<Eigen::VectorXd>();
    model.trainingMeasurements = matrix<Eigen::MatrixXd>();
    model.sex = text();
    model.plausibility.roughness = matrix<Eigen::VectorXd>();
    model.plausibility.leadingComponents = scalar<std::int32_t>();
    model.plausibility.leadingMahalanobis = matrix<Eigen::VectorXd>();
    model.plausibility.vertexBend = matrix<Eigen::VectorXf>();
    if (at_ != end_) fail("has a payload longer than its sections (" + std::to_string(end_ - at_) +
                          " bytes left over)");

    if (up.rows() != 3 || up.cols() != 1 || front.rows() != 3 || front.cols() != 1)
      fail("has malformed up/front axes");
    if (model.shapeSpace.mean.size() % 3 != 0 || model.shapeSpace.mean.size() == 0)
      fail("has a PCA mean of " + std::to_string(model.shapeSpace.mean.size()) +
           " coordinates, not a positive multiple of 3");
    const TopologySize topology{model.vertexCount(), static_cast<int>(model.faces.rows())};
    try {
      model.measurementSet =
          parseMeasurementSet(parseJson(setJson, name_ + " (measurement set)"), topology);
    } catch (const InputError& e) {
      fail(std::string("has an invalid measurement set: ") + e.what());
    }
    model.measurementSet.up = up.col(0);
    model.measurementSet.front = front.col(0);
    try {
      checkModel(model);
    } catch (const std::invalid_argument& e) {
      fail(std::string("is inconsistent: ") + e.what());
    }
    return model;
  }

private:
  void raw(void* data, std::size_t count) {
    if (end_ != 0 && count > end_ - at_) fail("is truncated inside a section");
    source_.read(static_cast<char*>(data), count);
    at_ += count;
  }
  template <typename T> T scalar() {
    T value{};
    raw(&value, sizeof value);
    return value;
  }
  std::string text() {
    const auto size = scalar<std::uint64_t>();
    if (size > end_ - at_) fail("is truncated inside a text section");
    std::string s(static_cast<std::size_t>(size), '\0');
    raw(s.data(), s.size());
    return s;
  }
  template <typename Matrix> Matrix matrix() {
    const auto rows = scalar<std::uint64_t>();
    const auto cols = scalar<std::uint64_t>();
    using Scalar = typename Matrix::Scalar;
    // Eigen's sizes are signed: past INT32_MAX even an empty (0 x n) matrix is corruption.
    if (rows > INT32_MAX || cols > INT32_MAX)
      fail("is corrupt: a " + std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
    const std::uint64_t left = (end_ - at_) / sizeof(Scalar);
    if (rows > left || (rows != 0 && cols > left / rows))
      fail("is truncated or corrupt: a " + std::to_string(rows) + " x " + std::to_string(cols) +
           " matrix does not fit in the " + std::to_string(end_ - at_) + " bytes left");
    if ((Matrix::ColsAtCompileTime == 1 && cols != 1) ||
        (Matrix::ColsAtCompileTime == 3 && cols != 3))
      fail("has a matrix of " + std::to_string(cols) + " columns where " +
           std::to_string(Matrix::ColsAtCompileTime) + " belong");
    Matrix m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    raw(m.data(), static_cast<std::size_t>(rows * cols) * sizeof(Scalar));
    return m;
  }
  void checkChecksum(std::uint64_t total) {
    source_.seek(0);
    uLong crc = crc32_z(0L, Z_NULL, 0);
    std::uint64_t left = total - trailerBytes;
    // At most 1 MB at a time, and no more than the file holds: allocating and zeroing 1 MB
    // for every small model was most of the model fuzzer's time (100 inputs/s).
    std::vector<char> buffer(static_cast<std::size_t>(std::min<std::uint64_t>(left, 1 << 20)));
    while (left > 0) {
      const auto chunk = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size()));
      source_.read(buffer.data(), chunk);
      crc = crc32_z(crc, reinterpret_cast<const Bytef*>(buffer.data()), chunk);
      left -= chunk;
    }
    std::uint32_t stored = 0;
    source_.read(reinterpret_cast<char*>(&stored), sizeof stored);
    if (stored != static_cast<std::uint32_t>(crc))
      fail("is corrupt: checksum mismatch (the file was damaged or changed after it was written)");
  }

  ByteSource& source_;
  std::string name_;
  std::uint64_t at_ = 0, end_ = 0;
};

std::string describeSize(const char* what, Eigen::Index rows, Eigen::Index cols) {
  return std::string(what) + " is " + std::to_string(rows) + " x " + std::to_string(cols);
}

} // namespace

void checkModel(const Model& model) {
  const auto fail = [](const std::string& reason) { throw std::invalid_argument(reason); };
  const ShapeSpace& pca = model.shapeSpace;
  const Eigen::Index dims = pca.mean.size();
  if (dims == 0 || dims % 3 != 0) fail("the PCA mean must hold 3 coordinates per vertex");
  const Eigen::Index k = pca.sd.size();
  if (k == 0) fail("the PCA has no components");
  if (pca.basis.rows() != dims || pca.basis.cols() != k)
    fail(describeSize("the PCA basis", pca.basis.rows(), pca.basis.cols()) + ", expected " +
         std::to_string(dims) + " x " + std::to_string(k));
  if (!pca.mean.allFinite() || !pca.basis.allFinite() || !pca.sd.allFinite())
    fail("the PCA holds non-finite numbers");
  if ((pca.sd.array() <= 0.0).any()) fail("a PCA standard deviation is not positive");

  if (model.faces.rows() == 0) fail("the template has no faces");
  if (model.faces.minCoeff() < 0 || model.faces.maxCoeff() >= dims / 3)
    fail("a template face refers to a vertex outside 0.." + std::to_string(dims / 3 - 1));

  const Eigen::Index m = model.measurementCount();
  if (m == 0) fail("the model has no measurements");
  const FeatureAnalysis& fa = model.featureAnalysis;
  if (fa.coefficients.rows() != k || fa.coefficients.cols() != m + 1)
    fail(describeSize("the feature analysis", fa.coefficients.rows(), fa.coefficients.cols()) +
         ", expected " + std::to_string(k) + " x " + std::to_string(m + 1));
  if (fa.componentRidges.size() != k)
    fail("the feature analysis has " + std::to_string(fa.componentRidges.size()) +
         " component ridges for " + std::to_string(k) + " components");
  if (!fa.coefficients.allFinite() || !std::isfinite(fa.ridge) || fa.ridge < 0.0 ||
      !fa.componentRidges.allFinite() || (fa.componentRidges.array() < 0.0).any())
    fail("the feature analysis holds non-finite numbers or a negative ridge");

  const MeasurementStatistics& st = model.measurementStatistics;
  if (st.mean.size() != m || st.min.size() != m || st.max.size() != m ||
      st.covariance.rows() != m || st.covariance.cols() != m)
    fail("the measurement statistics do not have one entry per measurement (" +
         std::to_string(m) + ")");
  if (!st.mean.allFinite() || !st.covariance.allFinite() || !st.min.allFinite() ||
      !st.max.allFinite())
    fail("the measurement statistics hold non-finite numbers");
  if (model.trainingMeasurements.cols() != m || model.trainingMeasurements.rows() < 2)
    fail(describeSize("the training measurements", model.trainingMeasurements.rows(),
                      model.trainingMeasurements.cols()) +
         ", expected at least 2 x " + std::to_string(m));
  if (!model.trainingMeasurements.allFinite())
    fail("the training measurements hold non-finite numbers");
  const PlausibilityReference& pr = model.plausibility;
  const Eigen::Index n = model.trainingMeasurements.rows();
  if (pr.roughness.size() != n || pr.leadingMahalanobis.size() != n)
    fail("the plausibility reference does not have one roughness and one distance per training "
         "subject (" + std::to_string(n) + ")");
  if (!pr.roughness.allFinite() || (pr.roughness.array() < 0.0).any() ||
      !std::is_sorted(pr.roughness.begin(), pr.roughness.end()) ||
      !pr.leadingMahalanobis.allFinite() || (pr.leadingMahalanobis.array() < 0.0).any() ||
      !std::is_sorted(pr.leadingMahalanobis.begin(), pr.leadingMahalanobis.end()))
    fail("the plausibility reference's roughness and distances must be finite, non-negative and "
         "ascending");
  if (pr.leadingComponents < 1 || pr.leadingComponents > k)
    fail("the plausibility reference names " + std::to_string(pr.leadingComponents) +
         " leading components of " + std::to_string(k));
  if (pr.vertexBend.size() != dims / 3 || !pr.vertexBend.allFinite() ||
      (pr.vertexBend.array() < 0.0f).any())
    fail("the plausibility reference needs one finite, non-negative bend per vertex");
  if (model.sex != "" && model.sex != "female" && model.sex != "male" && model.sex != "mixed")
    fail("the population's sex must be female, male, mixed or empty, not '" + model.sex + "'");
  if (!model.measurementSet.up.allFinite() || model.measurementSet.up.norm() == 0.0 ||
      !model.measurementSet.front.allFinite())
    fail("the up or front axis is not a finite, non-zero vector");
  // Landmark, part and measurement indices against the topology.
  for (const auto& [name, vertex] : model.measurementSet.landmarks)
    if (vertex < 0 || vertex >= dims / 3)
      fail("landmark '" + name + "' refers to vertex " + std::to_string(vertex) + " of " +
           std::to_string(dims / 3));
  for (const BodyPart& part : model.measurementSet.parts)
    for (const int f : part.faces)
      if (f < 0 || f >= model.faces.rows())
        fail("body part '" + part.name + "' refers to face " + std::to_string(f) + " of " +
             std::to_string(model.faces.rows()));
  Measurer(model.faces, model.measurementSet); // validates every measurement's indices
}

std::string encodeModel(const Model& model) {
  std::ostringstream out(std::ios::binary);
  writeModelTo(out, model);
  return std::move(out).str();
}

Model decodeModel(std::string_view bytes, const std::string& source) {
  MemorySource memory(bytes);
  return Parser(memory, source).parse(defaultLimits);
}

void writeModel(const std::filesystem::path& path, const Model& model) {
  writeFileAtomically(path, [&](std::ostream& out) { writeModelTo(out, model); });
}

Model readModel(const std::filesystem::path& path, const Limits& limits) {
  FileSource file(path); // refuses missing files, folders, FIFOs and devices
  try {
    return Parser(file, path.string()).parse(limits);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(path.string(), e.what());
  }
}

} // namespace mensura
