#pragma once
// Opens and reads input files safely: a file is opened without blocking and checked to be a
// regular file (or a symlink to one) before anything is read, so a FIFO, a socket or a device
// is refused with an InputError naming the path instead of hanging the reader.

#include <cstddef>
#include <filesystem>
#include <string>

namespace mensura {

// An open, regular, readable file; closes itself.
class ReadableFile {
public:
  // path: in, the file to open. Throws InputError naming the path: "file not found", "is a
  //       folder, not a file", "is a FIFO (named pipe), not a regular file", "cannot open: ...".
  explicit ReadableFile(const std::filesystem::path& path);
  ReadableFile(const ReadableFile&) = delete;
  ReadableFile& operator=(const ReadableFile&) = delete;
  ~ReadableFile();

  int descriptor() const { return fd_; }
  std::size_t size() const { return size_; } // bytes when opened
  // Hands the descriptor to a caller that closes it (e.g. zlib's gzdopen); -1 afterwards.
  int release();

private:
  int fd_ = -1;
  std::size_t size_ = 0;
};

// Reads a whole input file into memory in one go.
// path:     in, the file to read
// maxBytes: in, larger files are refused ("too large: N bytes, limit M") before reading
// Throws InputError naming the path (see ReadableFile) or the read error.
std::string readFileBytes(const std::filesystem::path& path, std::size_t maxBytes);

} // namespace mensura
