#pragma once
// The trained model on disk (.mensura-model): everything a prediction needs, so a model runs
// without its training set. Binary, little-endian, written atomically:
//
//   header   8 bytes magic "MENSMDL\x1a", u32 format version, u32 reserved (0),
//            u64 payload size
//   payload  sections in a fixed order: name, template faces, measurement set (the JSON of
//            core/io/MeasurementSetFile plus the up and front axes), PCA mean / basis / SDs,
//            feature analysis, measurement statistics, training measurements, roughness
//   trailer  u32 CRC-32 (zlib) of header and payload
//
// Matrices are u64 rows, u64 cols and the doubles (int32 for faces) in column-major order.
// Loading checks, in this order, and names the file and the reason in an InputError: magic,
// version, size (truncated or trailing bytes), checksum, then every size against every other
// (vertex count, components, measurements, subjects), finite numbers, positive SDs, face and
// landmark indices in range.

#include "core/common/Limits.h"
#include "core/model/Model.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace mensura {

inline constexpr char modelFileMagic[8] = {'M', 'E', 'N', 'S', 'M', 'D', 'L', '\x1a'};
inline constexpr std::uint32_t modelFormatVersion = 3; // 2: per-component ridges; 3: sex, plausibility reference
inline constexpr const char* modelFileExtension = ".mensura-model";

// Writes `model` to `path` atomically. Throws InputError naming the path on an OS error and
// std::invalid_argument for a model whose parts disagree in size.
void writeModel(const std::filesystem::path& path, const Model& model);

// Reads and validates a model file. limits: maxFileBytes (default 2 GiB) bounds the file.
// Throws InputError naming the file and the reason.
Model readModel(const std::filesystem::path& path, const Limits& limits = defaultLimits);

// The same from bytes in memory (tests); source names the bytes in messages.
std::string encodeModel(const Model& model);
Model decodeModel(std::string_view bytes, const std::string& source);

// Throws std::invalid_argument naming the first inconsistency (sizes, non-finite values,
// non-positive SDs, indices out of range); used before writing and after reading.
void checkModel(const Model& model);

} // namespace mensura
