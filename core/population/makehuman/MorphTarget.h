#pragma once
// A MakeHuman morph target (".target", optionally gzipped): sparse offsets that move some
// vertices of the base mesh, in the base mesh's units. A body is base + sum_k w_k * target_k.
// Format (data/makehuman/PROVENANCE.md): "#" comment lines, then one "<index> <dx> <dy> <dz>"
// line per moved vertex, 0-based indices in increasing order.

#include <Eigen/Core>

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

// Parses the text of a target file.
// text:        in, the whole (decompressed) file
// source:      in, the name used in errors (the file path)
// vertexCount: in, offsets of vertices >= vertexCount are dropped (MakeHuman targets also move
//              helper geometry that is not kept); indices are still checked to increase
// Throws InputError (source, line, reason) for a malformed line, a negative or repeated index, or
// a non-finite offset.
MorphTarget parseMorphTarget(std::string_view text, const std::string& source, int vertexCount);

// Reads a ".target" or ".target.gz" file (zlib reads both). Throws InputError if it cannot be
// read or is malformed.
MorphTarget readMorphTarget(const std::filesystem::path& path, int vertexCount);

// The target file for `name` (a path relative to the targets folder without extension, such as
// "macrodetails/height/male-young-averagemuscle-averageweight-maxheight"): "<name>.target" if it
// exists, else "<name>.target.gz", else an empty path.
std::filesystem::path findTargetFile(const std::filesystem::path& targetsDir,
                                     const std::string& name);

} // namespace mensura::makehuman
