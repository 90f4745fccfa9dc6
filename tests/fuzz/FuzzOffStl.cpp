// libFuzzer target: the two read-only mesh formats, OFF and STL, on the same bytes (both
// readers are cheap and their seeds are few), then the checks of FuzzSupport.

#include "core/io/OffFile.h"
#include "core/io/StlFile.h"
#include "tests/fuzz/FuzzSupport.h"
#include "tests/fuzz/FuzzTargets.h"

namespace mensura::fuzz {

void fuzzOffStl(std::string_view bytes) {
  MeshContents contents;
  if (readOrRefuse([&] { contents = readOff(bytes, "fuzz.off"); }))
    checkMeshContents(contents, MeshFormat::Off);
  if (readOrRefuse([&] { contents = readStl(bytes, "fuzz.stl"); }))
    checkMeshContents(contents, MeshFormat::Stl);
}

} // namespace mensura::fuzz

MENSURA_LIBFUZZER_ENTRY(mensura::fuzz::fuzzOffStl)
