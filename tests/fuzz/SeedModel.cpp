#include "tests/fuzz/SeedModel.h"

#include "core/io/ModelFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/model/Training.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>

namespace mensura::fuzz {

std::string makeSeedModel() {
  TrainingSetLoadOptions load;
  load.threads = 1;
  const TrainingSet set =
      loadTrainingSet(std::filesystem::path(MENSURA_TEST_DATA_DIR) / "sets" / "cylinders", load);
  TrainingOptions training;
  training.threads = 1;
  return encodeModel(trainModel(set, training));
}

void fixModelSizeAndChecksum(std::string& bytes) {
  const std::uint64_t payload = bytes.size() - modelHeaderBytes - modelTrailerBytes;
  std::memcpy(bytes.data() + 16, &payload, sizeof payload);
  const auto crc = static_cast<std::uint32_t>(
      crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()),
              bytes.size() - modelTrailerBytes));
  std::memcpy(bytes.data() + bytes.size() - modelTrailerBytes, &crc, sizeof crc);
}

} // namespace mensura::fuzz
