#include "core/io/StlFile.h"

#include "core/io/MeshBuilder.h"
#include "core/io/TextScanner.h"
#include "core/mesh/VertexNormals.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <numeric>
#include <type_traits>
#include <vector>

namespace mensura {
namespace {

constexpr std::size_t binaryHeaderBytes = 84;   // 80-byte comment + uint32 triangle count
constexpr std::size_t binaryTriangleBytes = 50; // normal, 3 corners, uint16 attribute

// The triangle soup as read: 9 coordinates and a place (line or triangle index) per triangle.
struct Soup {
  std::vector<double> corners;
  std::vector<long> places;
};

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// ASCII if it starts with "solid" and has "facet" soon after; many binary files also start with
// "solid" in their free-form header, but their size then matches the triangle count.
bool looksAscii(std::string_view bytes) {
  std::string_view rest = bytes;
  if (!equalsIgnoringCase(text::nextToken(rest), "solid")) return false;
  if (bytes.size() >= binaryHeaderBytes) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if constexpr (std::endian::native == std::endian::big) count = __builtin_bswap32(count);
    if (binaryHeaderBytes + binaryTriangleBytes * std::uint64_t{count} == bytes.size())
      return false;
  }
  std::string start(bytes.substr(0, 4096));
  std::transform(start.begin(), start.end(), start.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return start.find("facet") != std::string::npos || bytes.find('\0') == std::string_view::npos;
}

void readBinary(std::string_view bytes, MeshBuilder& builder, Soup& soup) {
  if (bytes.size() < binaryHeaderBytes)
    builder.fail("not an STL file: too short for binary STL (" + std::to_string(bytes.size()) +
                 " bytes) and no 'solid' keyword");
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  if constexpr (std::endian::native == std::endian::big) count = __builtin_bswap32(count);
  builder.checkCounts(0, count);
  const std::uint64_t needed = binaryHeaderBytes + binaryTriangleBytes * std::uint64_t{count};
  if (bytes.size() < needed)
    builder.fail("truncated: the header announces " + std::to_string(count) + " triangles (" +
                 std::to_string(needed) + " bytes), but the file has " +
                 std::to_string(bytes.size()) + " bytes");
  // More data than announced is a wrong count, not padding: it would drop the last triangles.
  if (bytes.size() - needed >= binaryTriangleBytes)
    builder.fail("the header announces " + std::to_string(count) + " triangles (" +
                 std::to_string(needed) + " bytes), but the file has " +
                 std::to_string(bytes.size()) + " bytes, room for " +
                 std::to_string((bytes.size() - binaryHeaderBytes) / binaryTriangleBytes) +
                 " triangles");
  soup.corners.resize(9 * std::size_t{count});
  soup.places.resize(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + binaryHeaderBytes + binaryTriangleBytes * t;
    for (int k = 0; k < 9; ++k) {
      std::uint32_t bits = 0;
      std::memcpy(&bits, record + 12 + 4 * k, 4); // after the facet normal
      if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
      soup.corners[9 * std::size_t{t} + static_cast<std::size_t>(k)] = std::bit_cast<float>(bits);
    }
    soup.places[t] = static_cast<long>(t);
  }
}

void readAscii(std::string_view text, MeshBuilder& builder, Soup& soup,
               std::vector<std::string>& warnings) {
  if (text::endsLinesWithCarriageReturns(text)) builder.fail(text::carriageReturnMessage());
  text::LineScanner lines(text);
  std::string_view line;
  enum class State { Outside, InSolid, InFacet, InLoop } state = State::Outside;
  int cornersInLoop = 0;
  bool facetHasLoop = false; // a facet holds exactly one loop: one triangle, one place
  long facetLine = 0;
  while (lines.next(line)) {
    const long number = lines.lineNumber();
    std::string_view rest = line;
    const std::string_view keyword = text::nextToken(rest);
    if (keyword.empty()) continue;
    const auto expect = [&](State wanted, const char* what) {
      if (state != wanted) builder.fail("unexpected " + text::quoted(keyword) + " " + what, number);
    };
    // What may follow a keyword on its line: nothing, unless said otherwise.
    const auto nothingAfter = [&](std::string_view tail) {
      if (!text::trim(tail).empty())
        builder.fail("unexpected " + text::quoted(text::trim(tail)) + " after " +
                         text::quoted(keyword),
                     number);
    };
    if (equalsIgnoringCase(keyword, "solid")) {
      expect(State::Outside, "inside a solid");
      state = State::InSolid;
    } else if (equalsIgnoringCase(keyword, "facet")) {
      expect(State::InSolid, "outside a solid or inside a facet");
      state = State::InFacet;
      facetHasLoop = false;
      facetLine = number;
      if (!text::trim(rest).empty()) { // "facet normal NX NY NZ" (some writers leave it out)
        if (!equalsIgnoringCase(text::nextToken(rest), "normal"))
          builder.fail("expected 'facet normal NX NY NZ', found " + text::quoted(text::trim(line)),
                       number);
        for (int k = 0; k < 3; ++k) {
          double value = 0;
          if (!text::parseNumber(text::nextToken(rest), value))
            builder.fail("expected 'facet normal NX NY NZ', found " +
                             text::quoted(text::trim(line)),
                         number);
        }
        nothingAfter(rest);
      }
      if (soup.places.size() >= builder.options().limits.maxFaces)
        builder.checkCounts(0, soup.places.size() + 1);
    } else if (equalsIgnoringCase(keyword, "outer")) {
      expect(State::InFacet, "outside a facet");
      if (facetHasLoop) builder.fail("facet has a second 'outer loop'; a facet is one triangle", number);
      if (!equalsIgnoringCase(text::nextToken(rest), "loop"))
        builder.fail("expected 'outer loop', found " + text::quoted(text::trim(line)), number);
      nothingAfter(rest);
      state = State::InLoop;
      cornersInLoop = 0;
    } else if (equalsIgnoringCase(keyword, "vertex")) {
      expect(State::InLoop, "outside an 'outer loop'");
      if (++cornersInLoop > 3) builder.fail("facet has more than three vertices", number);
      for (const char* axis : {"x", "y", "z"}) {
        const std::string_view token = text::nextToken(rest);
        double value = 0;
        if (!text::parseNumber(token, value))
          builder.fail(std::string("vertex: expected the ") + axis + " coordinate, found " +
                           text::quoted(token),
                       number);
        soup.corners.push_back(value);
      }
      nothingAfter(rest);
    } else if (equalsIgnoringCase(keyword, "endloop")) {
      expect(State::InLoop, "outside an 'outer loop'");
      nothingAfter(rest);
      if (cornersInLoop != 3)
        builder.fail("facet has " + std::to_string(cornersInLoop) +
                         " vertices; a face needs exactly three in STL",
                     number);
      state = State::InFacet;
      facetHasLoop = true;
    } else if (equalsIgnoringCase(keyword, "endfacet")) {
      expect(State::InFacet, "outside a facet or before 'endloop'");
      nothingAfter(rest);
      if (!facetHasLoop) builder.fail("facet without an 'outer loop'", number);
      soup.places.push_back(facetLine);
      state = State::InSolid;
    } else if (equalsIgnoringCase(keyword, "endsolid")) {
      expect(State::InSolid, "outside a solid or inside a facet");
      state = State::Outside;
    } else {
      builder.fail("unknown STL keyword " + text::quoted(keyword), number);
    }
  }
  if (state == State::InFacet || state == State::InLoop)
    builder.fail("truncated: the file ends inside the facet started here", facetLine);
  if (state == State::InSolid) warnings.push_back("the file ends without 'endsolid'");
}

// Welds corners with exactly equal coordinates (-0 equals +0) and feeds the builder.
void weld(const Soup& soup, bool ascii, MeshBuilder& builder) {
  const std::size_t cornerCount = soup.corners.size() / 3;
  const auto key = [&](std::size_t c) {
    return std::array<double, 3>{soup.corners[3 * c] + 0.0, soup.corners[3 * c + 1] + 0.0,
                                 soup.corners[3 * c + 2] + 0.0};
  };
  for (std::size_t c = 0; c < cornerCount; ++c)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(soup.corners[3 * c + static_cast<std::size_t>(k)]))
        builder.fail(ascii ? std::string("facet has a NaN or infinite coordinate")
                           : "triangle " + std::to_string(c / 3) +
                                 " has a NaN or infinite coordinate",
                     soup.places[c / 3]);

  std::vector<std::uint32_t> order(cornerCount);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a < b;
  });
  // Each corner's representative is the first corner with the same position.
  std::vector<std::uint32_t> representative(cornerCount);
  for (std::size_t i = 0; i < cornerCount;) {
    std::size_t j = i + 1;
    while (j < cornerCount && key(order[j]) == key(order[i]))
      ++j;
    for (std::size_t r = i; r < j; ++r)
      representative[order[r]] = order[i];
    i = j;
  }
  std::vector<int> vertexOf(cornerCount, -1);
  int vertices = 0;
  for (std::size_t c = 0; c < cornerCount; ++c) {
    if (representative[c] == c) {
      vertexOf[c] = vertices++;
      builder.addVertex(soup.corners[3 * c], soup.corners[3 * c + 1], soup.corners[3 * c + 2],
                        soup.places[c / 3]);
    } else {
      vertexOf[c] = vertexOf[representative[c]];
    }
  }
  for (std::size_t t = 0; t < cornerCount / 3; ++t)
    builder.addPolygon(&vertexOf[3 * t], 3, soup.places[t]);
}

} // namespace

MeshContents readStl(std::string_view bytes, const std::string& source,
                     const MeshReadOptions& options) {
  const bool ascii = looksAscii(bytes);
  MeshBuilder builder(source, options, ascii);
  if (bytes.empty()) builder.fail("empty file");
  Soup soup;
  std::vector<std::string> warnings;
  if (ascii)
    readAscii(bytes, builder, soup, warnings);
  else
    readBinary(bytes, builder, soup);
  if (soup.places.empty()) builder.fail("no facets: an empty STL file");
  builder.reserve(0, soup.places.size());
  weld(soup, ascii, builder);
  MeshContents contents = builder.finish();
  contents.report.warnings.insert(contents.report.warnings.end(), warnings.begin(), warnings.end());
  return contents;
}

namespace {

template <class T> void storeLittleEndian(std::string& out, std::size_t& at, T value) {
  static_assert(sizeof(T) == 2 || sizeof(T) == 4);
  auto bits = std::bit_cast<std::conditional_t<sizeof(T) == 2, std::uint16_t, std::uint32_t>>(value);
  if constexpr (std::endian::native == std::endian::big) {
    if constexpr (sizeof(T) == 2) bits = __builtin_bswap16(bits);
    else bits = __builtin_bswap32(bits);
  }
  std::memcpy(out.data() + at, &bits, sizeof bits);
  at += sizeof bits;
}

} // namespace

std::string encodeStl(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  std::string header = "Mensura " MENSURA_VERSION " binary STL";
  for (const std::string& comment : unitComments(options))
    header += "; " + comment;
  header.resize(80, ' ');
  const auto count = static_cast<std::uint32_t>(mesh.faceCount());
  std::string bytes = header;
  bytes.resize(binaryHeaderBytes + binaryTriangleBytes * std::size_t{count});
  std::size_t at = 80;
  storeLittleEndian(bytes, at, count);
  const Vertices normals = faceNormals(mesh);
  for (Eigen::Index t = 0; t < mesh.faces.rows(); ++t) {
    for (int k = 0; k < 3; ++k)
      storeLittleEndian(bytes, at, static_cast<float>(normals(t, k)));
    for (int corner = 0; corner < 3; ++corner)
      for (int k = 0; k < 3; ++k)
        storeLittleEndian(bytes, at, static_cast<float>(mesh.vertices(mesh.faces(t, corner), k)));
    storeLittleEndian(bytes, at, std::uint16_t{0});
  }
  return bytes;
}

} // namespace mensura
