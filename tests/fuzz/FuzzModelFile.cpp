// libFuzzer target: the model file (core/io/ModelFile.h). The input is decoded twice: as it is,
// and with the header's payload size and the trailing CRC-32 made to match, so that mutations
// reach the sections behind the checksum instead of all stopping at it.
// Checks: a model that decodes passes checkModel and survives encode -> decode -> encode
// byte for byte.

#include "core/io/ModelFile.h"
#include "tests/fuzz/FuzzSupport.h"
#include "tests/fuzz/FuzzTargets.h"
#include "tests/fuzz/SeedModel.h"

namespace mensura::fuzz {
namespace {

void decodeAndCheck(std::string_view bytes) {
  Model model;
  if (!readOrRefuse([&] { model = decodeModel(bytes, "fuzz.mensura-model"); })) return;
  try {
    checkModel(model);
  } catch (const std::invalid_argument& e) {
    throw Defect(std::string("a decoded model fails checkModel: ") + e.what());
  }
  const std::string encoded = encodeModel(model);
  Model again;
  try {
    again = decodeModel(encoded, "round trip.mensura-model");
  } catch (const InputError& e) {
    throw Defect(std::string("an encoded model does not decode: ") + e.what());
  }
  require(encodeModel(again) == encoded, "a model changes in an encode and decode");
}

} // namespace

void fuzzModelFile(std::string_view bytes) {
  decodeAndCheck(bytes);
  if (bytes.size() < modelHeaderBytes + modelTrailerBytes) return;
  std::string fixed(bytes);
  fixModelSizeAndChecksum(fixed);
  if (fixed != bytes) decodeAndCheck(fixed);
}

} // namespace mensura::fuzz

MENSURA_LIBFUZZER_ENTRY(mensura::fuzz::fuzzModelFile)
