#include "core/io/AtomicFolder.h"

#include "core/common/InputError.h"
#include "core/io/TemporaryPath.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mensura {
namespace {

namespace fs = std::filesystem;

// Absolute, without a trailing '/' or '.', and through a symlink to the folder it names.
fs::path resolvedTarget(const fs::path& target) {
  std::error_code error;
  fs::path path = fs::absolute(target, error).lexically_normal();
  if (error) path = target.lexically_normal();
  if (!path.has_filename() && path.has_parent_path()) path = path.parent_path();
  if (fs::is_symlink(path, error)) {
    const fs::path resolved = fs::weakly_canonical(path, error);
    if (!error) path = resolved;
  }
  return path;
}

void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd); // best effort: the files are complete either way
  ::close(fd);
}

} // namespace

AtomicFolder::AtomicFolder(const fs::path& target) : target_(resolvedTarget(target)) {
  const std::string name = target_.string();
  const fs::path parent = target_.parent_path();
  std::error_code error;
  fs::create_directories(parent, error);
  if (error) throw InputError(name, "cannot create the folder " + parent.string() + ": " +
                                        error.message());
  if (fs::exists(target_, error) && !fs::is_directory(target_, error))
    throw InputError(name, "exists and is not a folder");
  removeStaleTemporaries(parent);
  std::random_device entropy;
  std::mt19937_64 random(entropy() ^ static_cast<std::uint64_t>(::getpid()));
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path candidate = temporaryPathBeside(target_, random());
    if (::mkdir(candidate.c_str(), 0777) == 0) {
      temporary_ = candidate;
      return;
    }
    if (errno != EEXIST)
      throw InputError(name, "cannot write beside it in " + parent.string() + ": " +
                                 std::strerror(errno));
  }
  throw InputError(name, "cannot create a unique temporary folder in " + parent.string());
}

AtomicFolder::~AtomicFolder() {
  if (committed_ || temporary_.empty()) return;
  std::error_code ignored;
  fs::remove_all(temporary_, ignored);
}

void AtomicFolder::commit() {
  const std::string name = target_.string();
  const auto fail = [&](const char* what) {
    throw InputError(name, std::string(what) + ": " + std::strerror(errno));
  };
  syncFolder(temporary_);
  if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) ==
      0) {
    committed_ = true;
  } else if (errno == EEXIST) {
    if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) !=
        0)
      fail("cannot put the new folder in place");
    // The temporary name now holds the old folder; the destructor would remove it anyway.
    committed_ = true;
    std::error_code ignored;
    fs::remove_all(temporary_, ignored);
  } else if (errno == EINVAL || errno == ENOSYS) {
    // A file system without renameat2's flags: a plain rename, which works over an empty
    // folder or none; else refuse rather than leave a moment without the target.
    if (::rename(temporary_.c_str(), target_.c_str()) != 0)
      fail("cannot put the new folder in place (this file system cannot exchange folders)");
    committed_ = true;
  } else {
    fail("cannot put the new folder in place");
  }
  syncFolder(target_.parent_path());
}

} // namespace mensura
