#include "core/io/AtomicFile.h"

#include "core/common/InputError.h"
#include "core/io/TemporaryPath.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <random>
#include <streambuf>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mensura {
namespace {

std::string osReason(int error) {
  return std::strerror(error);
}

// Writes everything or reports errno; retries short writes and EINTR.
int writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

// An output stream buffer on a file descriptor that remembers the first write error.
class FileDescriptorBuffer : public std::streambuf {
public:
  explicit FileDescriptorBuffer(int fd) : fd_(fd) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }

protected:
  int_type overflow(int_type ch) override {
    if (!flushBuffer()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= static_cast<std::streamsize>(buffer_.size())) {
      // Large blocks go straight to the file.
      if (!flushBuffer()) return 0;
      if ((error_ = writeAll(fd_, s, static_cast<std::size_t>(n))) != 0) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }
  int sync() override { return flushBuffer() ? 0 : -1; }

private:
  bool flushBuffer() {
    if (error_ != 0) return false;
    const std::size_t pending = static_cast<std::size_t>(pptr() - pbase());
    error_ = writeAll(fd_, pbase(), pending);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

// The temporary file: created exclusively beside the target, removed unless committed.
class TemporaryFile {
public:
  explicit TemporaryFile(const std::filesystem::path& target) : target_(target) {
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
    std::random_device entropy;
    std::mt19937_64 random(entropy() ^ static_cast<std::uint64_t>(::getpid()));
    struct stat existing {};
    const bool targetExists = ::stat(target.c_str(), &existing) == 0;
    removeStaleTemporariesOnce(folder);
    for (int attempt = 0; attempt < 100; ++attempt) {
      path_ = temporaryPathBeside(target, random());
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd_ >= 0) break;
      if (errno != EEXIST)
        throw InputError(target.string(), "cannot create a temporary file in " + folder.string() +
                                              ": " + osReason(errno));
    }
    if (fd_ < 0)
      throw InputError(target.string(),
                       "cannot create a unique temporary file in " + folder.string());
    if (targetExists) ::fchmod(fd_, existing.st_mode & 07777); // keep the user's permissions
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(path_.c_str());
  }

  int fd() const { return fd_; }

  // fsync, close and rename over the target; then fsync the folder so the rename is durable.
  void commit() {
    if (::fsync(fd_) != 0) fail("cannot flush to disk");
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot close");
    if (::rename(path_.c_str(), target_.c_str()) != 0)
      fail("cannot rename the temporary file into place");
    committed_ = true;
    const std::filesystem::path folder = target_.has_parent_path() ? target_.parent_path() : ".";
    const int dirFd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
      ::fsync(dirFd); // best effort: the file itself is complete either way
      ::close(dirFd);
    }
  }

  [[noreturn]] void fail(const std::string& what, int error = errno) const {
    throw InputError(target_.string(), what + ": " + osReason(error));
  }

private:
  std::filesystem::path target_;
  std::filesystem::path path_;
  int fd_ = -1;
  bool committed_ = false;
};

// A symlinked target: replace the file it points to, not the link.
std::filesystem::path resolveSymlink(const std::filesystem::path& target) {
  std::error_code error;
  if (!std::filesystem::is_symlink(target, error)) return target;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(target, error);
  return error ? target : resolved;
}

} // namespace

void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(std::ostream&)>& write) {
  TemporaryFile temporary(resolveSymlink(target));
  FileDescriptorBuffer buffer(temporary.fd());
  std::ostream stream(&buffer);
  write(stream); // an exception leaves through ~TemporaryFile, which removes the file
  stream.flush();
  if (buffer.error() != 0) temporary.fail("cannot write", buffer.error());
  if (!stream) throw InputError(target.string(), "cannot write: the output stream failed");
  temporary.commit();
}

void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes) {
  TemporaryFile temporary(resolveSymlink(target));
  if (const int error = writeAll(temporary.fd(), bytes.data(), bytes.size()); error != 0)
    temporary.fail("cannot write", error);
  temporary.commit();
}

} // namespace mensura
