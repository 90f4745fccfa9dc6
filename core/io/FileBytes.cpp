#include "core/io/FileBytes.h"

#include "core/common/InputError.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mensura {
namespace {

std::string osReason() {
  return std::strerror(errno);
}

// What a file that is not a regular one is, for the message.
std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  return "is not a regular file";
}

} // namespace

ReadableFile::ReadableFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever. It is
  // cleared again once fstat has shown a regular file, for which it means nothing anyway.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) {
    if (errno == ENOENT) throw InputError(name, "file not found");
    throw InputError(name, "cannot open: " + osReason());
  }
  struct stat info {};
  if (::fstat(fd_, &info) != 0) {
    const std::string reason = "cannot read: " + osReason();
    ::close(fd_);
    throw InputError(name, reason);
  }
  if (!S_ISREG(info.st_mode)) {
    ::close(fd_);
    throw InputError(name, kindOf(info.st_mode));
  }
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
  size_ = static_cast<std::size_t>(info.st_size);
}

ReadableFile::~ReadableFile() {
  if (fd_ >= 0) ::close(fd_);
}

int ReadableFile::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

std::string readFileBytes(const std::filesystem::path& path, std::size_t maxBytes) {
  const ReadableFile file(path);
  const std::string name = path.string();
  const std::size_t size = file.size();
  if (size > maxBytes)
    throw InputError(name, "too large: " + std::to_string(size) + " bytes, limit " +
                               std::to_string(maxBytes));

  std::string bytes(size, '\0');
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(file.descriptor(), bytes.data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(name, "cannot read: " + osReason());
    if (n == 0) break; // the file shrank while we read it
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

} // namespace mensura
