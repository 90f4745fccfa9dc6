#pragma once
// A small valid model file to seed the model-file target: trained on the cylinder set of
// tests/data/sets (62 vertices, 3 subjects), so the seed is a few kilobytes and exercises
// every section of the format. Generated, not committed, because it is a build product.

#include <cstddef>
#include <string>

namespace mensura::fuzz {

// The bytes of the model file (encodeModel of trainModel of the cylinder set).
std::string makeSeedModel();

// Sets the header's payload size and the trailing CRC-32 of model-file bytes to match their
// content (bytes: in/out, at least header and trailer long), so that an edited or fuzzed file
// gets past the checksum to the sections behind it.
void fixModelSizeAndChecksum(std::string& bytes);
inline constexpr std::size_t modelHeaderBytes = 24; // magic, version, reserved, payload size
inline constexpr std::size_t modelTrailerBytes = 4; // CRC-32

} // namespace mensura::fuzz
