#include "core/population/makehuman/MorphTarget.h"

#include "core/common/InputError.h"
#include "core/common/NumberText.h"
#include "core/io/FileBytes.h"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <memory>
#include <system_error>

namespace mensura::makehuman {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// Splits on runs of spaces or tabs.
std::vector<std::string_view> fields(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t'))
      ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t')
      ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

template <class T> bool parseNumber(std::string_view s, T& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1); // from_chars refuses a leading '+'
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size();
}

} // namespace

MorphTarget parseMorphTarget(std::string_view text, const std::string& source, int vertexCount,
                             const MorphTargetLimits& limits) {
  MorphTarget target;
  long lineNumber = 0;
  long previous = -1;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trimmed(text.substr(pos, end - pos));
    pos = end + 1;
    ++lineNumber;
    if (line.empty() || line.front() == '#') continue;

    const std::vector<std::string_view> f = fields(line);
    if (f.size() != 4)
      throw InputError(source,
                       "expected '<vertex> <dx> <dy> <dz>', found " + std::to_string(f.size()) +
                           " fields",
                       lineNumber);
    long index = 0;
    if (!parseNumber(f[0], index) || index < 0)
      throw InputError(source, "vertex index '" + std::string(f[0]) + "' is not a number >= 0",
                       lineNumber);
    if (index <= previous)
      throw InputError(source,
                       "vertex index " + std::to_string(index) + " does not increase (previous " +
                           std::to_string(previous) + ")",
                       lineNumber);
    previous = index;
    double d[3];
    for (int k = 0; k < 3; ++k) {
      if (!parseNumber(f[1 + k], d[k]) || !std::isfinite(d[k]))
        throw InputError(source, "offset '" + std::string(f[1 + k]) + "' is not a finite number",
                         lineNumber);
      if (std::abs(d[k]) > limits.maxOffset)
        throw InputError(source,
                         "offset '" + std::string(f[1 + k]) + "' is out of range: a target " +
                             "moves a vertex by at most " + shortNumber(limits.maxOffset) +
                             " units of the base mesh (a body about 17 units tall)",
                         lineNumber);
    }
    if (index >= vertexCount) continue;
    target.indices.push_back(static_cast<int>(index));
    target.offsets.emplace_back(static_cast<float>(d[0]), static_cast<float>(d[1]),
                                static_cast<float>(d[2]));
  }
  return target;
}

MorphTarget readMorphTarget(const std::filesystem::path& path, int vertexCount,
                            const MorphTargetLimits& limits) {
  const std::string source = path.string();
  ReadableFile opened(path); // a FIFO or a folder is refused here, before zlib could block on it
  const std::size_t fileBytes = opened.size();
  struct Closer {
    void operator()(gzFile f) const { gzclose(f); }
  };
  // gzdopen reads plain files unchanged, so one path serves ".target" and ".target.gz".
  const std::unique_ptr<gzFile_s, Closer> file(gzdopen(opened.descriptor(), "rb"));
  if (!file) throw InputError(source, "cannot open the target file");
  opened.release(); // gzclose closes it now
  const double byRatio =
      std::max(static_cast<double>(limits.ratioFloor), limits.maxRatio * static_cast<double>(fileBytes));
  const std::size_t bound = byRatio >= static_cast<double>(limits.maxBytes)
                                ? limits.maxBytes
                                : static_cast<std::size_t>(byRatio);
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(file.get(), buffer, sizeof buffer);
    if (n < 0) {
      int code = Z_OK;
      const char* message = gzerror(file.get(), &code);
      throw InputError(source, std::string("cannot decompress: ") + (message ? message : "?"));
    }
    if (n == 0) {
      // A truncated stream ends without an error from gzread; gzerror tells.
      int code = Z_OK;
      const char* message = gzerror(file.get(), &code);
      if (code != Z_OK)
        throw InputError(source, std::string("cannot decompress: ") + (message ? message : "?"));
      break;
    }
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > bound)
      throw InputError(source,
                       bound == limits.maxBytes
                           ? "too large: more than " + std::to_string(limits.maxBytes) +
                                 " bytes decompressed, the limit for a target"
                           : "too large: decompresses to more than " + std::to_string(bound) +
                                 " bytes from " + std::to_string(fileBytes) + " (more than " +
                                 shortNumber(limits.maxRatio) +
                                 " times its size; a real target compresses about 3 times)");
  }
  return parseMorphTarget(text, source, vertexCount, limits);
}

std::filesystem::path findTargetFile(const std::filesystem::path& targetsDir,
                                     const std::string& name) {
  std::error_code ec;
  for (const char* ext : {".target", ".target.gz"}) {
    std::filesystem::path p = targetsDir / (name + ext);
    if (std::filesystem::exists(p, ec)) return p; // a FIFO or a folder is refused when read
  }
  return {};
}

} // namespace mensura::makehuman
