#include "core/io/TemporaryPath.h"

#include <algorithm>
#include <cerrno>
#include <mutex>
#include <set>
#include <string>

#include <signal.h>
#include <unistd.h>

namespace mensura {
namespace {

constexpr std::string_view marker = ".tmp-";

bool allDigits(std::string_view s) {
  return !s.empty() && s.size() <= 18 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool isRunning(long pid) {
  if (pid <= 0) return true; // never touch what we cannot attribute
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

} // namespace

std::filesystem::path temporaryPathBeside(const std::filesystem::path& target,
                                          std::uint64_t random) {
  const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : ".";
  std::string name = ".";
  name += target.filename().string();
  name += marker;
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(random % 1000000000);
  return folder / name;
}

std::optional<long> temporaryOwner(std::string_view name) {
  if (name.size() < 2 || name.front() != '.') return std::nullopt;
  const std::size_t at = name.rfind(marker);
  if (at == std::string_view::npos || at < 1) return std::nullopt;
  const std::string_view rest = name.substr(at + marker.size());
  const std::size_t dash = rest.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const std::string_view pid = rest.substr(0, dash), random = rest.substr(dash + 1);
  if (!allDigits(pid) || !allDigits(random)) return std::nullopt;
  return std::stol(std::string(pid));
}

void removeStaleTemporaries(const std::filesystem::path& folder) {
  std::error_code error;
  for (std::filesystem::directory_iterator it(folder, error), end; !error && it != end;
       it.increment(error)) {
    const std::optional<long> owner = temporaryOwner(it->path().filename().string());
    if (!owner || *owner == ::getpid() || isRunning(*owner)) continue;
    std::error_code ignored;
    std::filesystem::remove_all(it->path(), ignored);
  }
}

void removeStaleTemporariesOnce(const std::filesystem::path& folder) {
  static std::mutex mutex;
  static std::set<std::string> done;
  std::error_code error;
  const std::filesystem::path key = std::filesystem::absolute(folder, error).lexically_normal();
  {
    const std::lock_guard lock(mutex);
    if (!done.insert(key.string()).second) return;
  }
  removeStaleTemporaries(folder);
}

} // namespace mensura
