#pragma once
// Writes a folder as a whole, the way AtomicFile writes a file: everything goes into a hidden
// temporary folder beside the target (".NAME.tmp-PID-RANDOM"), which then takes the target's
// place in one rename. A crash, a kill -9 or a full disk therefore leaves either the old folder
// or the complete new one, never a mix of both; a killed writer's temporary folder is removed
// by the next atomic write beside it (TemporaryPath.h).

#include <filesystem>

namespace mensura {

class AtomicFolder {
public:
  // target: in, the folder to create or replace. Its parent folders are created if needed. A
  //         symlink to a folder is followed (the folder it points to is replaced).
  // Throws InputError naming the target when the temporary folder cannot be made beside it
  // (permission, missing or read-only parent, a file in the way), so that a caller can find
  // out before doing the work whose result it will write.
  explicit AtomicFolder(const std::filesystem::path& target);
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;
  ~AtomicFolder(); // removes the temporary folder unless committed

  const std::filesystem::path& path() const { return temporary_; } // write here
  const std::filesystem::path& target() const { return target_; }

  // Puts the written folder in the target's place: renamed when there is no target, else
  // exchanged with it in one step (renameat2 RENAME_EXCHANGE) and the old one removed. Throws
  // InputError naming the target; the old folder is then untouched.
  void commit();

private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

} // namespace mensura
