#pragma once
// The one way Mensura writes a file: into a temporary file beside the target, flushed and
// fsync'ed, then renamed over the target. A crash, a kill -9 or a full disk therefore leaves
// either the old file or the complete new one, never a half-written file where a good one was.
// The temporary file a killed writer leaves behind (".NAME.tmp-PID-RANDOM") is removed by the
// first atomic write of a later process to that folder (TemporaryPath.h).

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace mensura {

// Writes `target` atomically with what `write` puts into the stream.
// target: in, the file to create or replace; its folder must exist. An existing target keeps
//         its permission bits.
// write:  in, fills the (binary) stream; it may throw.
// Throws InputError naming `target` and the OS reason (permission, disk full, missing folder)
// when the file cannot be written. An exception thrown by `write` is rethrown unchanged. On any
// failure the temporary file is removed and the old target is left untouched.
void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(std::ostream&)>& write);

// The same for bytes already in memory.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

} // namespace mensura
