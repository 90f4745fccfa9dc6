// libFuzzer target: the PLY reader (ASCII and both binary encodings), then the checks of
// FuzzSupport on what it read.

#include "core/io/PlyFile.h"
#include "tests/fuzz/FuzzSupport.h"
#include "tests/fuzz/FuzzTargets.h"

namespace mensura::fuzz {

void fuzzPly(std::string_view bytes) {
  MeshContents contents;
  if (readOrRefuse([&] { contents = readPly(bytes, "fuzz.ply"); }))
    checkMeshContents(contents, MeshFormat::Ply);
}

} // namespace mensura::fuzz

MENSURA_LIBFUZZER_ENTRY(mensura::fuzz::fuzzPly)
