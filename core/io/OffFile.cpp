#include "core/io/OffFile.h"

#include "core/io/MeshBuilder.h"
#include "core/io/TextScanner.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <vector>

namespace mensura {
namespace {

class OffParser {
public:
  OffParser(std::string_view text, const std::string& source, const MeshReadOptions& options)
      : text_(text), lines_(text), builder_(source, options, true) {}

  MeshContents parse() {
    if (text_.empty()) builder_.fail("empty file");
    if (const std::size_t at = text::findBinaryByte(text_); at != std::string_view::npos)
      builder_.fail("not a text file: binary data at byte " + std::to_string(at) +
                    " (binary OFF is not supported)");
    if (text::endsLinesWithCarriageReturns(text_)) builder_.fail(text::carriageReturnMessage());
    const std::string_view first = nextContentLine("the OFF keyword");
    std::string_view rest = first;
    const std::string_view keyword = text::nextToken(rest);
    std::int64_t number = 0;
    if (text::parseNumber(keyword, number)) {
      rest = first; // Geomview's OFF makes the keyword optional: the counts come first
    } else {
      readKeyword(keyword);
      if (text::trim(rest).empty()) rest = nextContentLine("the vertex and face counts");
    }
    const std::int64_t vertexCount = count(rest, "vertex"), faceCount = count(rest, "face");
    const long countLine = lines_.lineNumber();

    // Each vertex takes at least "0 0 0\n" and each face "3 0 1 2\n": refuse impossible counts
    // before allocating anything.
    builder_.checkCounts(static_cast<std::size_t>(vertexCount),
                         static_cast<std::size_t>(faceCount));
    if (static_cast<std::uint64_t>(vertexCount) > text_.size() / 6 ||
        static_cast<std::uint64_t>(faceCount) > text_.size() / 8)
      builder_.fail("truncated: the header announces " + std::to_string(vertexCount) +
                        " vertices and " + std::to_string(faceCount) +
                        " faces, more than the file's " + std::to_string(text_.size()) +
                        " bytes can hold",
                    countLine);
    builder_.reserve(static_cast<std::size_t>(vertexCount), static_cast<std::size_t>(faceCount));

    std::vector<double> colours;
    if (hasColour_) colours.reserve(3 * static_cast<std::size_t>(vertexCount));
    for (std::int64_t v = 0; v < vertexCount; ++v) {
      std::string_view line = nextContentLine("vertex " + std::to_string(v));
      double values[10];
      int found = 0;
      const int wanted = 3 + (hasNormal_ ? 3 : 0) + (hasColour_ ? 3 : 0);
      for (std::string_view token = text::nextToken(line); !token.empty() && found < 10;
           token = text::nextToken(line)) {
        if (!text::parseNumber(token, values[found]))
          builder_.fail("vertex: expected a number, found " + text::quoted(token), line_);
        ++found;
      }
      if (found < wanted)
        builder_.fail("vertex has " + std::to_string(found) + " numbers, expected " +
                          std::to_string(wanted),
                      line_);
      builder_.addVertex(values[0], values[1], values[2], line_);
      if (hasColour_) {
        const int c = hasNormal_ ? 6 : 3;
        colours.insert(colours.end(), {values[c], values[c + 1], values[c + 2]});
      }
    }

    std::vector<int> corners;
    for (std::int64_t f = 0; f < faceCount; ++f) {
      std::string_view line = nextContentLine("face " + std::to_string(f));
      std::int64_t cornerCount = 0;
      const std::string_view first = text::nextToken(line);
      if (!text::parseNumber(first, cornerCount) || cornerCount < 0)
        builder_.fail("face: expected the number of vertices, found " + text::quoted(first), line_);
      corners.clear();
      for (std::int64_t k = 0; k < cornerCount; ++k) {
        const std::string_view token = text::nextToken(line);
        std::int64_t index = 0;
        if (token.empty())
          builder_.fail("face announces " + std::to_string(cornerCount) + " vertices but lists " +
                            std::to_string(k),
                        line_);
        if (!text::parseNumber(token, index))
          builder_.fail("face: expected a vertex index, found " + text::quoted(token), line_);
        if (index < 0 || index >= vertexCount)
          builder_.fail("face refers to vertex " + std::to_string(index) + ", but there are only " +
                            std::to_string(vertexCount) + " vertices",
                        line_);
        corners.push_back(static_cast<int>(index));
      }
      builder_.addPolygon(corners.data(), corners.size(), line_); // trailing face colour ignored
    }
    return builder_.finish(toColours(colours));
  }

private:
  // The next line that is not blank or a comment, without its comment.
  std::string_view nextContentLine(const std::string& what) {
    std::string_view line;
    while (lines_.next(line)) {
      line_ = lines_.lineNumber();
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
        line = line.substr(0, hash);
      if (!text::trim(line).empty()) return line;
    }
    builder_.fail("truncated: the file ends before " + what, lines_.lineNumber());
  }

  void readKeyword(std::string_view keyword) {
    std::string_view k = keyword;
    if (k.starts_with("ST")) k.remove_prefix(2); // texture coordinates, ignored
    if (k.starts_with("C")) {
      hasColour_ = true;
      k.remove_prefix(1);
    }
    if (k.starts_with("N")) {
      hasNormal_ = true;
      k.remove_prefix(1);
    }
    if (k.starts_with("4") || k.starts_with("n"))
      builder_.fail("only 3D OFF files are supported, not " + text::quoted(keyword), line_);
    if (k != "OFF")
      builder_.fail("not an OFF file: it starts with " + text::quoted(keyword), line_);
  }

  std::int64_t count(std::string_view& rest, const char* what) {
    const std::string_view token = text::nextToken(rest);
    std::int64_t value = 0;
    if (!text::parseNumber(token, value) || value < 0) {
      // A count too big for 64 bits is still a count: say so, not "malformed".
      const bool digits = token.size() > 15 && std::all_of(token.begin(), token.end(), [](char c) {
                            return c >= '0' && c <= '9';
                          });
      if (digits) {
        const bool vertices = std::string_view(what) == "vertex";
        const Limits& limits = builder_.options().limits;
        builder_.fail("too large: " + std::string(token) + (vertices ? " vertices" : " faces") +
                          ", limit " +
                          std::to_string(vertices ? limits.maxVertices : limits.maxFaces),
                      line_);
      }
      builder_.fail(std::string("expected the ") + what + " count, found " + text::quoted(token),
                    line_);
    }
    return value;
  }

  VertexColours toColours(const std::vector<double>& colours) const {
    if (colours.empty()) return {};
    const double largest = *std::max_element(colours.begin(), colours.end());
    const double scale = largest > 1.0 ? 1.0 : 255.0; // 0..255 integers or 0..1 floats
    VertexColours result(static_cast<Eigen::Index>(colours.size() / 3), 3);
    for (std::size_t i = 0; i < colours.size(); ++i) {
      const double value = std::isfinite(colours[i]) ? colours[i] * scale : 0.0;
      result.data()[i] = static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 255.0)));
    }
    return result;
  }

  std::string_view text_;
  text::LineScanner lines_;
  MeshBuilder builder_;
  long line_ = 1;
  bool hasColour_ = false;
  bool hasNormal_ = false;
};

} // namespace

MeshContents readOff(std::string_view text, const std::string& source,
                     const MeshReadOptions& options) {
  return OffParser(text, source, options).parse();
}

} // namespace mensura
