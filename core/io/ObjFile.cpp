#include "core/io/ObjFile.h"

#include "core/io/MeshBuilder.h"
#include "core/io/TextScanner.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace mensura {
namespace {

// Statements of the OBJ specification that carry nothing a triangle mesh needs.
bool isIgnoredStatement(std::string_view keyword) {
  static constexpr std::string_view ignored[] = {
      "vt",    "vn",       "vp",       "o",    "s",      "usemtl", "mtllib",     "l",
      "p",     "cstype",   "deg",      "bmat", "step",   "curv",   "curv2",      "surf",
      "parm",  "trim",     "hole",     "scrv", "sp",     "end",    "con",        "mg",
      "bevel", "c_interp", "d_interp", "lod",  "usemap", "maplib", "shadow_obj", "trace_obj",
      "ctech", "stech",    "call",     "csh"};
  return std::find(std::begin(ignored), std::end(ignored), keyword) != std::end(ignored);
}

// Counts lines that start with `v ` and `f ` (tab too), for the limits and to reserve once.
void countStatements(std::string_view text, std::size_t& vertices, std::size_t& faces) {
  vertices = faces = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    while (at < text.size() && (text[at] == ' ' || text[at] == '\t'))
      ++at;
    if (at + 1 < text.size() && (text[at + 1] == ' ' || text[at + 1] == '\t')) {
      if (text[at] == 'v') ++vertices;
      if (text[at] == 'f') ++faces;
    }
    const void* newline = std::memchr(text.data() + at, '\n', text.size() - at);
    if (!newline) break;
    at = static_cast<std::size_t>(static_cast<const char*>(newline) - text.data()) + 1;
  }
}

class ObjParser {
public:
  ObjParser(std::string_view text, const std::string& source, const MeshReadOptions& options)
      : text_(text), builder_(source, options, true, 1) {}

  MeshContents parse() {
    if (text_.empty()) builder_.fail("empty file");
    if (const std::size_t at = text::findBinaryByte(text_); at != std::string_view::npos)
      builder_.fail("not a text file: binary data at byte " + std::to_string(at));
    if (text::endsLinesWithCarriageReturns(text_)) builder_.fail(text::carriageReturnMessage());
    std::size_t vertices = 0, faces = 0;
    countStatements(text_, vertices, faces);
    builder_.reserve(vertices, faces);

    text::LineScanner lines(text_);
    std::string_view line;
    while (lines.next(line)) {
      line_ = lines.lineNumber();
      std::string_view rest = line;
      const std::string_view keyword = text::nextToken(rest);
      if (keyword.empty() || keyword.front() == '#') continue;
      if (!line.empty() && text::trim(line).ends_with('\\'))
        builder_.fail("line continuation ('\\') is not supported", line_);
      if (keyword == "v")
        vertex(rest);
      else if (keyword == "f")
        face(rest);
      else if (keyword == "g")
        group(text::trim(rest));
      else if (keyword == "vt" || keyword == "vn") // the most common ignored lines, first
        continue;
      else if (keyword == "l" || keyword == "p")
        ++ignoredElements_;
      else if (text::findBinaryByte(line, line.size()) != std::string_view::npos)
        builder_.fail("not a text file: binary data on this line", line_);
      else if (!isIgnoredStatement(keyword))
        builder_.fail("unknown statement " + text::quoted(keyword), line_);
    }

    MeshContents contents = builder_.finish(colours());
    contents.groupNames = std::move(groupNames_);
    if (ignoredElements_ > 0)
      contents.report.warnings.push_back("ignored " + std::to_string(ignoredElements_) +
                                         " line and point element(s)");
    if (!colourWarning_.empty()) contents.report.warnings.push_back(colourWarning_);
    return contents;
  }

private:
  double number(std::string_view& rest, const char* what) {
    const std::string_view token = text::nextToken(rest);
    double value = 0;
    if (token.empty()) builder_.fail(std::string("vertex has no ") + what + " coordinate", line_);
    if (!text::parseNumber(token, value))
      builder_.fail("vertex: expected a number, found " + text::quoted(token), line_);
    return value;
  }

  void vertex(std::string_view rest) {
    const double x = number(rest, "x"), y = number(rest, "y"), z = number(rest, "z");
    builder_.addVertex(x, y, z, line_);
    double extra[4];
    int extras = 0;
    for (std::string_view token = text::nextToken(rest); !token.empty();
         token = text::nextToken(rest)) {
      if (extras == 4)
        builder_.fail("vertex has too many numbers; expected x y z [w] or x y z r g b", line_);
      if (!text::parseNumber(token, extra[extras]))
        builder_.fail("vertex: expected a number, found " + text::quoted(token), line_);
      ++extras;
    }
    if (extras == 2)
      builder_.fail("vertex has 5 numbers; expected x y z [w] or x y z r g b", line_);
    if (extras >= 3) {
      colours_.insert(colours_.end(), {extra[0], extra[1], extra[2]});
      ++colouredVertices_;
    }
  }

  // One corner: v, v/vt, v//vn or v/vt/vn. Returns the 0-based vertex index.
  int corner(std::string_view token) {
    const char* next = token.data();
    const char* const end = next + token.size();
    std::int64_t index = 0;
    if (!text::parseInteger(next, end, index) || (next != end && *next != '/'))
      builder_.fail("face: expected a vertex index, found " + text::quoted(token), line_);
    // The texture and normal parts only need to be well-formed: the mesh does not use them.
    for (int part = 0; part < 2 && next != end; ++part) {
      ++next; // the '/'
      if (next != end && *next != '/') {
        std::int64_t ignored = 0;
        if (!text::parseInteger(next, end, ignored) || ignored == 0)
          builder_.fail("face: malformed corner " + text::quoted(token), line_);
      }
      if (next != end && *next != '/')
        builder_.fail("face: malformed corner " + text::quoted(token), line_);
    }
    if (next != end) builder_.fail("face: malformed corner " + text::quoted(token), line_);

    const auto defined = static_cast<std::int64_t>(builder_.vertexCount());
    if (index == 0) builder_.fail("face uses vertex index 0; OBJ indices start at 1", line_);
    if (index < 0) {
      if (-index > defined)
        builder_.fail("face uses relative index " + std::to_string(index) + ", but only " +
                          std::to_string(defined) + " vertices come before it",
                      line_);
      return static_cast<int>(defined + index);
    }
    if (index > INT_MAX)
      builder_.fail("face refers to vertex " + std::to_string(index) + ", beyond any limit", line_);
    return static_cast<int>(index - 1);
  }

  void face(std::string_view rest) {
    corners_.clear();
    for (std::string_view token = text::nextToken(rest); !token.empty();
         token = text::nextToken(rest))
      corners_.push_back(corner(token));
    if (currentGroup_ < 0) group("default");
    builder_.addPolygon(corners_.data(), corners_.size(), line_, currentGroup_);
  }

  void group(std::string_view name) {
    if (name.empty()) name = "default";
    const auto [it, inserted] =
        groupIndex_.try_emplace(std::string(name), static_cast<int>(groupNames_.size()));
    if (inserted) groupNames_.emplace_back(name);
    currentGroup_ = it->second;
  }

  VertexColours colours() {
    if (colouredVertices_ == 0) return {};
    if (colouredVertices_ != builder_.vertexCount()) {
      colourWarning_ = "ignored vertex colours: only " + std::to_string(colouredVertices_) + " of " +
                      std::to_string(builder_.vertexCount()) + " vertices have one";
      return {};
    }
    // Channels are 0..1 by convention; some exporters write 0..255.
    const double largest = *std::max_element(colours_.begin(), colours_.end());
    const double scale = largest > 1.0 ? 1.0 : 255.0;
    if (largest > 1.0) colourWarning_ = "vertex colours read as 0..255, not 0..1";
    VertexColours result(static_cast<Eigen::Index>(colouredVertices_), 3);
    for (std::size_t i = 0; i < colours_.size(); ++i) {
      const double value = std::isfinite(colours_[i]) ? colours_[i] * scale : 0.0;
      result.data()[i] = static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 255.0)));
    }
    return result;
  }

  std::string_view text_;
  MeshBuilder builder_;
  long line_ = 0;
  std::vector<int> corners_;
  std::vector<double> colours_;
  std::size_t colouredVertices_ = 0;
  std::string colourWarning_;
  long ignoredElements_ = 0;
  int currentGroup_ = -1;
  std::vector<std::string> groupNames_;
  std::unordered_map<std::string, int> groupIndex_;
};

template <class T> void appendNumber(std::string& out, T value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

} // namespace

MeshContents readObj(std::string_view text, const std::string& source,
                     const MeshReadOptions& options) {
  return ObjParser(text, source, options).parse();
}

std::string encodeObj(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  const VertexColours* colours = options.colours;
  const Vertices* normals = options.normals;
  std::string body = "# written by Mensura " MENSURA_VERSION "\n# " +
                     std::to_string(mesh.vertexCount()) + " vertices, " +
                     std::to_string(mesh.faceCount()) + " triangles\n";
  for (const std::string& comment : unitComments(options))
    body += "# " + comment + "\n";
  body.reserve(body.size() +
               static_cast<std::size_t>(mesh.vertexCount()) *
                   (64 + (colours ? 32 : 0) + (normals ? 64 : 0)) +
               static_cast<std::size_t>(mesh.faceCount()) * (normals ? 48 : 24));
  const auto appendRow = [&body](const char* keyword, const Vertices& rows, Eigen::Index v) {
    body += keyword;
    for (int k = 0; k < 3; ++k) {
      body += ' ';
      appendNumber(body, rows(v, k)); // shortest form that reads back exactly
    }
  };
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    appendRow("v", mesh.vertices, v);
    if (colours)
      for (int k = 0; k < 3; ++k) {
        body += ' ';
        appendNumber(body, static_cast<double>((*colours)(v, k)) / 255.0);
      }
    body += '\n';
  }
  if (normals)
    for (Eigen::Index v = 0; v < normals->rows(); ++v) {
      appendRow("vn", *normals, v);
      body += '\n';
    }
  for (Eigen::Index t = 0; t < mesh.faces.rows(); ++t) {
    body += 'f';
    for (int k = 0; k < 3; ++k) {
      body += ' ';
      appendNumber(body, mesh.faces(t, k) + 1);
      if (normals) { // the normal of a corner is its vertex's: the same index
        body += "//";
        appendNumber(body, mesh.faces(t, k) + 1);
      }
    }
    body += '\n';
  }
  return body;
}

void writeObj(std::ostream& out, const TriangleMesh& mesh, const MeshWriteOptions& options) {
  const std::string bytes = encodeObj(mesh, options);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

} // namespace mensura
