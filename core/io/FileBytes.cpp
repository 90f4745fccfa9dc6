#include "core/io/FileBytes.h"

#include "core/common/InputError.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mensura {

std::string readFileBytes(const std::filesystem::path& path, std::size_t maxBytes) {
  const std::string name = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError(name, errno == ENOENT ? std::string("file not found")
                                           : "cannot open: " + std::string(std::strerror(errno)));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};

  struct stat info {};
  if (::fstat(fd, &info) != 0)
    throw InputError(name, "cannot read: " + std::string(std::strerror(errno)));
  if (S_ISDIR(info.st_mode)) throw InputError(name, "is a folder, not a file");
  if (!S_ISREG(info.st_mode)) throw InputError(name, "is not a regular file");
  const auto size = static_cast<std::size_t>(info.st_size);
  if (size > maxBytes)
    throw InputError(name, "too large: " + std::to_string(size) + " bytes, limit " +
                               std::to_string(maxBytes));

  std::string bytes(size, '\0');
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, bytes.data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(name, "cannot read: " + std::string(std::strerror(errno)));
    if (n == 0) break; // the file shrank while we read it
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

} // namespace mensura
