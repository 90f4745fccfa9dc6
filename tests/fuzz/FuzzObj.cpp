// libFuzzer target: the Wavefront OBJ reader, then the checks of FuzzSupport on what it read.

#include "core/io/ObjFile.h"
#include "tests/fuzz/FuzzSupport.h"
#include "tests/fuzz/FuzzTargets.h"

namespace mensura::fuzz {

void fuzzObj(std::string_view bytes) {
  MeshContents contents;
  if (readOrRefuse([&] { contents = readObj(bytes, "fuzz.obj"); }))
    checkMeshContents(contents, MeshFormat::Obj);
}

} // namespace mensura::fuzz

MENSURA_LIBFUZZER_ENTRY(mensura::fuzz::fuzzObj)
