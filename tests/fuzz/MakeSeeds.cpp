// Writes the generated seeds of the fuzz targets (today: the model file of SeedModel.h) into
// the folder given as the only argument. Run at build time by the `fuzzers` target.

#include "tests/fuzz/SeedModel.h"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <folder>\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path folder = argv[1];
    std::filesystem::create_directories(folder);
    const std::string model = mensura::fuzz::makeSeedModel();
    std::ofstream(folder / "cylinders.mensura-model", std::ios::binary)
        .write(model.data(), static_cast<std::streamsize>(model.size()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
