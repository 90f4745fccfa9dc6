#pragma once
// A MakeHuman morph target (".target", optionally gzipped): sparse offsets that move some
// vertices of the base mesh, in the base mesh's units. A body is base + sum_k w_k * target_k.
// Format (data/makehuman/PROVENANCE.md): "#" comment lines, then one "<index> <dx> <dy> <dz>"
// line per moved vertex, 0-based indices in increasing order.

#include <Eigen/Core>

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mensura::makehuman {

struct MorphTarget {
  std::vector<int> indices;             // moved vertices, strictly increasing
  std::vector<Eigen::Vector3f> offsets; // one per index; float halves the memory of ~600 targets

  bool empty() const { return indices.empty(); }
};

// What a target file may hold; past these it is refused before it can fill the memory. The
// largest of MakeHuman's 1,280 targets is 0.46 MB of text (19,158 lines) and compresses 3:1, so
// a decompressed size past maxBytes, or past maxRatio times the file's size, is a gzip bomb or
// not a target. maxOffset: the base mesh is about 17 units tall; an offset beyond this is
// damage (and 1e300 would overflow the float it is stored in).
struct MorphTargetLimits {
  std::size_t maxBytes = std::size_t{64} << 20; // decompressed
  double maxRatio = 100.0;                     // decompressed bytes per byte of the file
  std::size_t ratioFloor = std::size_t{1} << 20; // the ratio applies above this many bytes
  double maxOffset = 1000.0;                   // per coordinate, in base mesh units
};

// Parses the text of a target file.
// text:        in, the whole (decompressed) file
// source:      in, the name used in errors (the file path)
// vertexCount: in, offsets of vertices >= vertexCount are dropped (MakeHuman targets also move
//              helper geometry that is not kept); indices are still checked to increase
// limits:      in, maxOffset bounds every offset
// Throws InputError (source, line, reason) for a malformed line, a negative or repeated index, or
// a non-finite or out-of-range offset.
MorphTarget parseMorphTarget(std::string_view text, const std::string& source, int vertexCount,
                             const MorphTargetLimits& limits = {});

// Reads a ".target" or ".target.gz" file (zlib reads both). Throws InputError if it is not a
// regular file (a FIFO, a folder), cannot be read, decompresses past the limits or is malformed.
MorphTarget readMorphTarget(const std::filesystem::path& path, int vertexCount,
                            const MorphTargetLimits& limits = {});

// The target file for `name` (a path relative to the targets folder without extension, such as
// "macrodetails/height/male-young-averagemuscle-averageweight-maxheight"): "<name>.target" if it
// exists, else "<name>.target.gz", else an empty path. Anything of that name counts, so that a
// FIFO or a folder is refused by readMorphTarget rather than reported missing.
std::filesystem::path findTargetFile(const std::filesystem::path& targetsDir,
                                     const std::string& name);

} // namespace mensura::makehuman
