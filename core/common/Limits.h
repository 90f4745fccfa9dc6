#pragma once
// Size limits past which input is refused with an InputError that names the limit, instead of
// running out of memory. Chosen so that the largest real registered sets fit with a wide margin
// (CAESAR-style sets: a few thousand subjects of ~60k triangles). Documented in docs/limits.md.

#include <cstddef>

namespace mensura {

struct Limits {
  std::size_t maxFileBytes = std::size_t{2} << 30;   // 2 GiB per mesh or JSON file
  std::size_t maxVertices = 5'000'000;
  std::size_t maxFaces = 10'000'000;
  std::size_t maxSubjects = 20'000;
  // Subjects x template vertices of one training set: the loader keeps every subject's
  // coordinates (24 bytes a vertex), so this bounds a set at 6 GB, while 20,000 subjects of a
  // 5-million-vertex template would pass the two limits above and still need 2.4 TB.
  std::size_t maxSetVertices = 250'000'000;
  std::size_t maxMeasurements = 1'000;
  std::size_t maxLandmarks = 10'000;
  std::size_t maxJsonDepth = 64;
  std::size_t maxJsonBytes = std::size_t{256} << 20; // 256 MiB per JSON file (manifests, designs)
  // Values (numbers, strings, arrays, objects...) per JSON file: each costs ~50-100 bytes in the
  // tree, so bytes alone would let 256 MiB of "[0,0,..." grow to ~9 GB before any check.
  std::size_t maxJsonValues = 2'000'000;
  // Cells per CSV table (each is a std::string of 32 bytes or more): ANSUR II has 0.7 million.
  std::size_t maxTableCells = 10'000'000;
  std::size_t maxBodyParts = 1'000;
};

// The limits used when a caller passes none.
inline constexpr Limits defaultLimits{};

} // namespace mensura
