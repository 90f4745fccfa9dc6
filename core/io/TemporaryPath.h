#pragma once
// The temporary files and folders that atomic writes put beside their target, named
// ".NAME.tmp-PID-RANDOM" (hidden, on the target's file system so that a rename is atomic), and
// the removal of those that a killed writer left behind.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

namespace mensura {

// target: in, the file or folder to be written; random: in, makes the name unique per attempt.
std::filesystem::path temporaryPathBeside(const std::filesystem::path& target,
                                          std::uint64_t random);

// The process id in a temporary's file name, or nullopt for any other name.
std::optional<long> temporaryOwner(std::string_view fileName);

// Removes the temporaries in `folder` whose writer is no longer running (its process id is
// gone), files and folders alike; errors are ignored (a leftover is untidy, not wrong).
// Atomic file writes call it once per folder in a process, before their first write there (a
// folder of 6,000 subjects is not listed 6,000 times); folder writes, which are rare, every time.
void removeStaleTemporaries(const std::filesystem::path& folder);
void removeStaleTemporariesOnce(const std::filesystem::path& folder);

} // namespace mensura
