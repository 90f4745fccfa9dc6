#pragma once
// Reads a whole input file into memory in one go, refusing missing files, folders and files
// past the byte limit with an InputError that names the path.

#include <cstddef>
#include <filesystem>
#include <string>

namespace mensura {

// path:     in, the file to read
// maxBytes: in, larger files are refused ("too large: N bytes, limit M") before reading
std::string readFileBytes(const std::filesystem::path& path, std::size_t maxBytes);

} // namespace mensura
