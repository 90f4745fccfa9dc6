#pragma once
// What the fuzz targets share: the defect exception, the checks on a mesh that was read, and
// the libFuzzer entry point.

#include "core/common/InputError.h"
#include "core/io/MeshFile.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mensura::fuzz {

// A check the fuzzed code failed: it accepted the input but produced something wrong.
struct Defect : std::logic_error {
  using std::logic_error::logic_error;
};

// Throws Defect(what) unless `condition` holds.
void require(bool condition, const std::string& what);

// Runs read(), treating an InputError as the correct answer to bad input.
// Returns true when read() succeeded; any other exception escapes.
template <class Read> bool readOrRefuse(Read&& read) {
  try {
    read();
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// The invariants every successful mesh read must satisfy (indices in range, finite coordinates,
// per-triangle and per-vertex arrays of the right length), and that the mesh survives a
// round trip through Mensura's own PLY and OBJ writers and readers bit for bit.
// contents: in, a successful read; format: in, the format it was read from
void checkMeshContents(const MeshContents& contents, MeshFormat format);

// For LLVMFuzzerTestOneInput: calls target(bytes); an exception that escapes is printed with
// its type and message and the process aborts, which libFuzzer reports as a crash.
int runTarget(void (*target)(std::string_view), const std::uint8_t* data, std::size_t size);

} // namespace mensura::fuzz

// Defines libFuzzer's entry point for one target (only in the --preset fuzz build).
#ifdef MENSURA_LIBFUZZER
#define MENSURA_LIBFUZZER_ENTRY(target)                                                           \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {           \
    return mensura::fuzz::runTarget(target, data, size);                                        \
  }
#else
#define MENSURA_LIBFUZZER_ENTRY(target)
#endif
