#include "core/io/PlyFile.h"

#include "core/common/InputError.h"
#include "core/io/MeshBuilder.h"
#include "core/io/TextScanner.h"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstring>
#include <optional>
#include <type_traits>
#include <vector>

namespace mensura {
namespace {

enum class Encoding { Ascii, LittleEndian, BigEndian };
enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> typeNamed(std::string_view name) {
  static constexpr std::pair<std::string_view, Type> names[] = {
      {"char", Type::Int8},      {"int8", Type::Int8},       {"uchar", Type::UInt8},
      {"uint8", Type::UInt8},    {"short", Type::Int16},     {"int16", Type::Int16},
      {"ushort", Type::UInt16},  {"uint16", Type::UInt16},   {"int", Type::Int32},
      {"int32", Type::Int32},    {"uint", Type::UInt32},     {"uint32", Type::UInt32},
      {"float", Type::Float32},  {"float32", Type::Float32}, {"double", Type::Float64},
      {"float64", Type::Float64}};
  for (const auto& [typeName, type] : names)
    if (typeName == name) return type;
  return std::nullopt;
}

// Calls f(std::type_identity<T>{}) with T the C++ type of a PLY scalar type: one switch for
// the sizes, the kinds and the binary loads below.
template <class F> decltype(auto) withScalarType(Type type, F&& f) {
  switch (type) {
  case Type::Int8: return f(std::type_identity<std::int8_t>{});
  case Type::UInt8: return f(std::type_identity<std::uint8_t>{});
  case Type::Int16: return f(std::type_identity<std::int16_t>{});
  case Type::UInt16: return f(std::type_identity<std::uint16_t>{});
  case Type::Int32: return f(std::type_identity<std::int32_t>{});
  case Type::UInt32: return f(std::type_identity<std::uint32_t>{});
  case Type::Float32: return f(std::type_identity<float>{});
  case Type::Float64: break;
  }
  return f(std::type_identity<double>{});
}

std::size_t sizeOf(Type type) {
  return withScalarType(type, []<class T>(std::type_identity<T>) { return sizeof(T); });
}

bool isInteger(Type type) {
  return withScalarType(type, []<class T>(std::type_identity<T>) { return std::is_integral_v<T>; });
}

struct Property {
  std::string name;
  Type type = Type::Float32; // of the value, or of the list items
  bool isList = false;
  Type countType = Type::UInt8;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  long line = 0;

  int find(std::string_view property) const {
    for (std::size_t i = 0; i < properties.size(); ++i)
      if (properties[i].name == property) return static_cast<int>(i);
    return -1;
  }
  bool fixedSize() const {
    return std::none_of(properties.begin(), properties.end(),
                        [](const Property& p) { return p.isList; });
  }
  // The fewest bytes one instance can take: binary, or ASCII (one digit and a separator each).
  // triangleList: in, a list that must hold at least three items (a face's vertex indices),
  // or -1; so that a short file cannot announce millions of faces and have them reserved.
  std::size_t minimumBytes(Encoding encoding, int triangleList = -1) const {
    std::size_t bytes = 0;
    for (std::size_t i = 0; i < properties.size(); ++i) {
      const Property& p = properties[i];
      const std::size_t items = static_cast<int>(i) == triangleList ? 3 : 0;
      if (encoding == Encoding::Ascii)
        bytes += 2 * (1 + items);
      else
        bytes += p.isList ? sizeOf(p.countType) + items * sizeOf(p.type) : sizeOf(p.type);
    }
    return encoding == Encoding::Ascii && bytes > 0 ? bytes - 1 : bytes;
  }
};

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::size_t dataOffset = 0; // first byte after end_header's line
  long dataLine = 0;          // line number of the first data line (ASCII)
};

// The header is text even in binary files, so its errors always carry a line number.
class HeaderErrors {
public:
  explicit HeaderErrors(const std::string& source) : source_(source) {}
  [[noreturn]] void fail(const std::string& reason, std::optional<long> line = {}) const {
    throw InputError(source_, reason, line);
  }

private:
  const std::string& source_;
};

Header parseHeader(std::string_view bytes, const HeaderErrors& builder) {
  text::LineScanner lines(bytes);
  std::string_view line;
  if (!lines.next(line) || text::trim(line) != "ply")
    builder.fail("not a PLY file: it does not start with 'ply'", 1L);
  Header header;
  bool haveFormat = false;
  while (true) {
    if (!lines.next(line))
      builder.fail("truncated header: no 'end_header' line", lines.lineNumber());
    const long lineNumber = lines.lineNumber();
    std::string_view rest = line;
    const std::string_view keyword = text::nextToken(rest);
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
    if (keyword == "format") {
      const std::string_view format = text::nextToken(rest);
      if (format == "ascii")
        header.encoding = Encoding::Ascii;
      else if (format == "binary_little_endian")
        header.encoding = Encoding::LittleEndian;
      else if (format == "binary_big_endian")
        header.encoding = Encoding::BigEndian;
      else
        builder.fail("unknown PLY format " + text::quoted(format), lineNumber);
      // Version 1.0 is the only one there is; another is a file this reader cannot know.
      const std::string_view version = text::nextToken(rest);
      if (!version.empty() && version != "1.0" && version != "1")
        builder.fail("PLY version " + text::quoted(version) + " is not supported; Mensura reads "
                     "version 1.0",
                     lineNumber);
      haveFormat = true;
    } else if (keyword == "element") {
      Element element;
      element.name = std::string(text::nextToken(rest));
      element.line = lineNumber;
      std::int64_t count = 0;
      const std::string_view countText = text::nextToken(rest);
      if (element.name.empty() || !text::parseNumber(countText, count) || count < 0) {
        // A count too big for 64 bits is still a count: say so, not "malformed".
        if (!countText.empty() && std::all_of(countText.begin(), countText.end(),
                                              [](char c) { return c >= '0' && c <= '9'; }))
          builder.fail("too large: element '" + element.name + "' announces " +
                           std::string(countText) + " instances",
                       lineNumber);
        builder.fail("malformed element line, expected 'element NAME COUNT'", lineNumber);
      }
      element.count = static_cast<std::uint64_t>(count);
      for (const Element& other : header.elements)
        if (other.name == element.name)
          builder.fail("element '" + element.name + "' is declared twice", lineNumber);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) builder.fail("property before any element", lineNumber);
      Property property;
      std::string_view typeName = text::nextToken(rest);
      if (typeName == "list") {
        property.isList = true;
        const auto countType = typeNamed(text::nextToken(rest));
        if (!countType || !isInteger(*countType))
          builder.fail("a list's length must have an integer type", lineNumber);
        property.countType = *countType;
        typeName = text::nextToken(rest);
      }
      const auto type = typeNamed(typeName);
      if (!type) builder.fail("unknown property type " + text::quoted(typeName), lineNumber);
      property.type = *type;
      property.name = std::string(text::nextToken(rest));
      if (property.name.empty()) builder.fail("property without a name", lineNumber);
      Element& element = header.elements.back();
      if (element.find(property.name) >= 0)
        builder.fail("property '" + property.name + "' is declared twice in element '" +
                         element.name + "'",
                     lineNumber);
      element.properties.push_back(std::move(property));
    } else {
      builder.fail("unknown header line starting with " + text::quoted(keyword), lineNumber);
    }
  }
  if (!haveFormat) builder.fail("the header has no 'format' line");
  header.dataOffset = lines.offset();
  header.dataLine = lines.lineNumber() + 1;
  return header;
}

// What the reader extracts from the vertex and face elements.
struct Layout {
  const Element* vertex = nullptr;
  int x = -1, y = -1, z = -1;
  std::array<int, 3> colour{-1, -1, -1};
  const Element* face = nullptr;
  int indices = -1;
};

Layout findLayout(const Header& header, const HeaderErrors& builder) {
  Layout layout;
  for (const Element& element : header.elements) {
    if (element.name == "vertex") {
      layout.vertex = &element;
      layout.x = element.find("x");
      layout.y = element.find("y");
      layout.z = element.find("z");
      if (layout.x < 0 || layout.y < 0 || layout.z < 0)
        builder.fail("the vertex element has no x, y and z properties", element.line);
      for (const int p : {layout.x, layout.y, layout.z})
        if (element.properties[static_cast<std::size_t>(p)].isList)
          builder.fail("vertex coordinate '" +
                           element.properties[static_cast<std::size_t>(p)].name + "' is a list",
                       element.line);
      const char* names[2][3] = {{"red", "green", "blue"},
                                 {"diffuse_red", "diffuse_green", "diffuse_blue"}};
      for (const auto& channelNames : names) {
        std::array<int, 3> channels{};
        for (int c = 0; c < 3; ++c)
          channels[static_cast<std::size_t>(c)] = element.find(channelNames[c]);
        const bool complete = std::all_of(channels.begin(), channels.end(), [&](int p) {
          return p >= 0 && !element.properties[static_cast<std::size_t>(p)].isList;
        });
        if (complete && layout.colour[0] < 0) layout.colour = channels;
      }
    } else if (element.name == "face") {
      layout.face = &element;
      layout.indices = element.find("vertex_indices");
      if (layout.indices < 0) layout.indices = element.find("vertex_index");
      if (layout.indices < 0 ||
          !element.properties[static_cast<std::size_t>(layout.indices)].isList)
        builder.fail("the face element has no 'vertex_indices' list", element.line);
      if (!isInteger(element.properties[static_cast<std::size_t>(layout.indices)].type))
        builder.fail("face vertex indices must have an integer type", element.line);
    }
  }
  if (!layout.vertex) builder.fail("no vertex element in the header");
  if (!layout.face) builder.fail("no face element: a point cloud, not a surface mesh");
  return layout;
}

std::uint8_t colourChannel(double value, Type type) {
  if (!std::isfinite(value)) return 0;
  const double scaled = isInteger(type) ? value : value * 255.0;
  return static_cast<std::uint8_t>(std::lround(std::clamp(scaled, 0.0, 255.0)));
}

// ---- binary ---------------------------------------------------------------------------------

template <class T> T load(const char* p, bool swap) {
  if constexpr (sizeof(T) == 1) {
    T value;
    std::memcpy(&value, p, 1);
    return value;
  } else {
    using Bits =
        std::conditional_t<sizeof(T) == 2, std::uint16_t,
                           std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>;
    Bits bits;
    std::memcpy(&bits, p, sizeof bits);
    if (swap) {
      if constexpr (sizeof(T) == 2) bits = __builtin_bswap16(bits);
      if constexpr (sizeof(T) == 4) bits = __builtin_bswap32(bits);
      if constexpr (sizeof(T) == 8) bits = __builtin_bswap64(bits);
    }
    return std::bit_cast<T>(bits);
  }
}

double loadNumber(const char* p, Type type, bool swap) {
  return withScalarType(type, [&]<class T>(std::type_identity<T>) -> double {
    return static_cast<double>(load<T>(p, swap));
  });
}

std::int64_t loadInteger(const char* p, Type type, bool swap) {
  return withScalarType(type, [&]<class T>(std::type_identity<T>) -> std::int64_t {
    if constexpr (std::is_integral_v<T>)
      return load<T>(p, swap);
    else
      return 0; // float types are refused in the header
  });
}

class BinaryReader {
public:
  BinaryReader(std::string_view data, bool swap, const MeshBuilder& builder)
      : p_(data.data()), end_(data.data() + data.size()), swap_(swap), builder_(builder) {}

  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }

  void need(std::size_t bytes, const Element& element, std::uint64_t index) const {
    if (remaining() < bytes)
      builder_.fail("truncated: the file ends inside " + element.name + " " +
                    std::to_string(index) + " of " + std::to_string(element.count));
  }
  const char* peek() const { return p_; }
  const char* take(std::size_t bytes) {
    const char* at = p_;
    p_ += bytes;
    return at;
  }
  double number(Type type) { return loadNumber(take(sizeOf(type)), type, swap_); }
  std::int64_t integer(Type type) { return loadInteger(take(sizeOf(type)), type, swap_); }
  bool swap() const { return swap_; }

private:
  const char* p_;
  const char* end_;
  bool swap_;
  const MeshBuilder& builder_;
};

// Reads a list length, checking that its items fit in what is left of the file.
std::uint64_t readListLength(BinaryReader& in, const Property& property, const Element& element,
                             std::uint64_t index, const MeshBuilder& builder) {
  in.need(sizeOf(property.countType), element, index);
  const std::int64_t length = in.integer(property.countType);
  if (length < 0)
    builder.fail(element.name + " " + std::to_string(index) + " has a negative list length");
  const auto items = static_cast<std::uint64_t>(length);
  if (items > in.remaining() / sizeOf(property.type))
    builder.fail("truncated: the file ends inside " + element.name + " " + std::to_string(index) +
                 " of " + std::to_string(element.count));
  return items;
}

void skipElementBinary(BinaryReader& in, const Element& element, const MeshBuilder& builder) {
  if (element.fixedSize()) {
    const std::size_t record = element.minimumBytes(Encoding::LittleEndian);
    if (record > 0 && element.count > in.remaining() / record)
      builder.fail("truncated: the file ends inside element '" + element.name + "'");
    in.take(static_cast<std::size_t>(element.count) * record);
    return;
  }
  for (std::uint64_t i = 0; i < element.count; ++i)
    for (const Property& property : element.properties) {
      if (property.isList) {
        const std::uint64_t items = readListLength(in, property, element, i, builder);
        in.take(static_cast<std::size_t>(items) * sizeOf(property.type));
      } else {
        in.need(sizeOf(property.type), element, i);
        in.take(sizeOf(property.type));
      }
    }
}

void readVerticesBinary(BinaryReader& in, const Layout& layout, MeshBuilder& builder,
                        VertexColours& colours) {
  const Element& element = *layout.vertex;
  const bool hasColour = layout.colour[0] >= 0;
  if (hasColour) colours.resize(static_cast<Eigen::Index>(element.count), 3);
  if (!element.fixedSize()) {
    // Rare: a list among the vertex properties, so each record is parsed in turn.
    std::vector<double> values(element.properties.size());
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (property.isList) {
          const std::uint64_t items = readListLength(in, property, element, i, builder);
          in.take(static_cast<std::size_t>(items) * sizeOf(property.type));
        } else {
          in.need(sizeOf(property.type), element, i);
          values[p] = in.number(property.type);
        }
      }
      const auto at = [&](int p) { return values[static_cast<std::size_t>(p)]; };
      builder.addVertex(at(layout.x), at(layout.y), at(layout.z), static_cast<long>(i));
      if (hasColour)
        for (int c = 0; c < 3; ++c) {
          const int p = layout.colour[static_cast<std::size_t>(c)];
          colours(static_cast<Eigen::Index>(i), c) =
              colourChannel(at(p), element.properties[static_cast<std::size_t>(p)].type);
        }
    }
    return;
  }
  // Fixed-size records: read the wanted properties at their offsets.
  std::vector<std::size_t> offsets;
  std::size_t record = 0;
  for (const Property& property : element.properties) {
    offsets.push_back(record);
    record += sizeOf(property.type);
  }
  if (element.count > in.remaining() / std::max<std::size_t>(record, 1))
    builder.fail("truncated: the vertex element needs " + std::to_string(element.count) + " x " +
                 std::to_string(record) + " bytes, but only " + std::to_string(in.remaining()) +
                 " are left");
  const auto typeOf = [&](int p) { return element.properties[static_cast<std::size_t>(p)].type; };
  const auto offsetOf = [&](int p) { return offsets[static_cast<std::size_t>(p)]; };
  const Type tx = typeOf(layout.x), ty = typeOf(layout.y), tz = typeOf(layout.z);
  const std::size_t ox = offsetOf(layout.x), oy = offsetOf(layout.y), oz = offsetOf(layout.z);
  const bool swap = in.swap();
  for (std::uint64_t i = 0; i < element.count; ++i) {
    const char* r = in.take(record);
    builder.addVertex(loadNumber(r + ox, tx, swap), loadNumber(r + oy, ty, swap),
                      loadNumber(r + oz, tz, swap), static_cast<long>(i));
    if (hasColour)
      for (int c = 0; c < 3; ++c) {
        const int p = layout.colour[static_cast<std::size_t>(c)];
        colours(static_cast<Eigen::Index>(i), c) =
            colourChannel(loadNumber(r + offsetOf(p), typeOf(p), swap), typeOf(p));
      }
  }
}

// The usual face element, `list uchar int|uint vertex_indices` alone, read a record at a time.
// Returns the number of faces read; stops early (for the general reader to take over and
// report) at anything else: a polygon, a bad index, the end of the data.
template <bool swap>
std::uint64_t readTrianglesFast(BinaryReader& in, const Layout& layout, MeshBuilder& builder) {
  const Element& element = *layout.face;
  const Property& list = element.properties.front();
  if (element.properties.size() != 1 || list.countType != Type::UInt8 ||
      (list.type != Type::Int32 && list.type != Type::UInt32))
    return 0;
  const auto vertexCount = static_cast<std::uint32_t>(layout.vertex->count);
  std::uint64_t i = 0;
  for (; i < element.count && in.remaining() >= 13; ++i) {
    const char* record = in.peek();
    if (static_cast<std::uint8_t>(record[0]) != 3) break;
    std::uint32_t corner[3];
    std::memcpy(corner, record + 1, 12);
    if constexpr (swap)
      for (std::uint32_t& c : corner)
        c = __builtin_bswap32(c);
    // A negative int reads as a huge uint: one comparison checks both ends.
    if (corner[0] >= vertexCount || corner[1] >= vertexCount || corner[2] >= vertexCount) break;
    builder.addTriangle(static_cast<int>(corner[0]), static_cast<int>(corner[1]),
                        static_cast<int>(corner[2]), static_cast<long>(i));
    in.take(13);
  }
  return i;
}

void readFacesBinary(BinaryReader& in, const Layout& layout, MeshBuilder& builder) {
  const Element& element = *layout.face;
  const std::uint64_t vertexCount = layout.vertex->count;
  std::vector<int> corners;
  const std::uint64_t fast = in.swap() ? readTrianglesFast<true>(in, layout, builder)
                                       : readTrianglesFast<false>(in, layout, builder);
  for (std::uint64_t i = fast; i < element.count; ++i) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Property& property = element.properties[p];
      if (!property.isList) {
        in.need(sizeOf(property.type), element, i);
        in.take(sizeOf(property.type));
        continue;
      }
      const std::uint64_t items = readListLength(in, property, element, i, builder);
      if (static_cast<int>(p) != layout.indices) {
        in.take(static_cast<std::size_t>(items) * sizeOf(property.type));
        continue;
      }
      corners.resize(static_cast<std::size_t>(items));
      for (std::uint64_t k = 0; k < items; ++k) {
        const std::int64_t index = in.integer(property.type);
        if (index < 0 || static_cast<std::uint64_t>(index) >= vertexCount)
          builder.fail("face " + std::to_string(i) + " refers to vertex " + std::to_string(index) +
                       ", but there are only " + std::to_string(vertexCount) + " vertices");
        corners[static_cast<std::size_t>(k)] = static_cast<int>(index);
      }
      builder.addPolygon(corners.data(), corners.size(), static_cast<long>(i));
    }
  }
}

// ---- ASCII ----------------------------------------------------------------------------------

class AsciiReader {
public:
  AsciiReader(std::string_view data, long firstLine, const MeshBuilder& builder)
      : data_(data), line_(firstLine), builder_(builder) {}

  long line() const { return line_; }

  std::string_view token(const Element& element, std::uint64_t index) {
    while (position_ < data_.size()) {
      const char c = data_[position_];
      if (c == '\n')
        ++line_;
      else if (!text::isBlank(c))
        break;
      ++position_;
    }
    if (position_ >= data_.size())
      builder_.fail("truncated: the file ends inside " + element.name + " " +
                        std::to_string(index) + " of " + std::to_string(element.count),
                    line_);
    const std::size_t start = position_;
    while (position_ < data_.size() && data_[position_] != '\n' && !text::isBlank(data_[position_]))
      ++position_;
    return data_.substr(start, position_ - start);
  }
  double number(const Element& element, std::uint64_t index) {
    const std::string_view t = token(element, index);
    double value = 0;
    if (!text::parseNumber(t, value))
      builder_.fail(element.name + " " + std::to_string(index) + ": expected a number, found " +
                        text::quoted(t),
                    line_);
    return value;
  }
  std::int64_t integer(const Element& element, std::uint64_t index) {
    const std::string_view t = token(element, index);
    std::int64_t value = 0;
    if (!text::parseNumber(t, value))
      builder_.fail(element.name + " " + std::to_string(index) + ": expected an integer, found " +
                        text::quoted(t),
                    line_);
    return value;
  }
  bool atEnd() {
    while (position_ < data_.size() &&
           (data_[position_] == '\n' || text::isBlank(data_[position_])))
      if (data_[position_++] == '\n') ++line_;
    return position_ >= data_.size();
  }

private:
  std::string_view data_;
  std::size_t position_ = 0;
  long line_;
  const MeshBuilder& builder_;
};

void readElementAscii(AsciiReader& in, const Element& element, const Layout& layout,
                      MeshBuilder& builder, VertexColours& colours) {
  const bool isVertex = &element == layout.vertex;
  const bool isFace = &element == layout.face;
  if (element.properties.empty()) return; // nothing to read, however many instances
  if (isVertex && layout.colour[0] >= 0) colours.resize(static_cast<Eigen::Index>(element.count), 3);
  std::vector<double> values(element.properties.size());
  std::vector<int> corners;
  for (std::uint64_t i = 0; i < element.count; ++i) {
    long faceLine = 0;
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const Property& property = element.properties[p];
      if (!property.isList) {
        values[p] = in.number(element, i);
        if (property.type == Type::Float32) // as the binary reader would see it
          values[p] = static_cast<float>(values[p]);
        continue;
      }
      const std::int64_t items = in.integer(element, i);
      if (items < 0)
        builder.fail(element.name + " " + std::to_string(i) + " has a negative list length",
                     in.line());
      const bool wanted = isFace && static_cast<int>(p) == layout.indices;
      if (wanted) {
        faceLine = in.line();
        corners.clear();
      }
      for (std::int64_t k = 0; k < items; ++k) {
        const std::int64_t value = in.integer(element, i);
        if (!wanted) continue;
        if (value < 0 || static_cast<std::uint64_t>(value) >= layout.vertex->count)
          builder.fail("face refers to vertex " + std::to_string(value) + ", but there are only " +
                           std::to_string(layout.vertex->count) + " vertices",
                       in.line());
        corners.push_back(static_cast<int>(value));
      }
    }
    if (isVertex) {
      const auto at = [&](int p) { return values[static_cast<std::size_t>(p)]; };
      builder.addVertex(at(layout.x), at(layout.y), at(layout.z), in.line());
      if (layout.colour[0] >= 0)
        for (int c = 0; c < 3; ++c) {
          const int p = layout.colour[static_cast<std::size_t>(c)];
          colours(static_cast<Eigen::Index>(i), c) =
              colourChannel(at(p), element.properties[static_cast<std::size_t>(p)].type);
        }
    } else if (isFace) {
      builder.addPolygon(corners.data(), corners.size(), faceLine);
    }
  }
}

// ---- when the data does not fit the header -------------------------------------------------
// A header whose counts or byte order do not match its data makes the reader fail somewhere
// later ("face 0 refers to vertex 33554432"). These look for the cause once a read has failed,
// so that the message names it.

// Binary: the bytes a record of `element` takes, if all its properties are fixed-size; for the
// face element, a triangle (a list of three indices) is assumed.
std::optional<std::size_t> recordBytes(const Element& element, const Layout& layout) {
  std::size_t bytes = 0;
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    const Property& property = element.properties[p];
    if (!property.isList) {
      bytes += sizeOf(property.type);
    } else if (&element == layout.face && static_cast<int>(p) == layout.indices) {
      bytes += sizeOf(property.countType) + 3 * sizeOf(property.type);
    } else {
      return std::nullopt;
    }
  }
  return bytes;
}

// The vertex count the data's size implies when every other count is right and the faces are
// triangles, if that is another count than the header's.
std::optional<std::uint64_t> impliedVertexCount(const Header& header, const Layout& layout,
                                                std::string_view data) {
  std::uint64_t others = 0;
  std::optional<std::size_t> vertexBytes;
  for (const Element& element : header.elements) {
    const std::optional<std::size_t> record = recordBytes(element, layout);
    if (!record) return std::nullopt;
    if (&element == layout.vertex)
      vertexBytes = record;
    else
      others += element.count * *record;
  }
  if (!vertexBytes || *vertexBytes == 0 || others > data.size()) return std::nullopt;
  const std::uint64_t rest = data.size() - others;
  if (rest % *vertexBytes != 0 || rest / *vertexBytes == layout.vertex->count) return std::nullopt;
  return rest / *vertexBytes;
}

// Binary: the first face's indices, read at the offset the header implies, in the header's byte
// order and swapped; a byte order that is wrong shows as indices in range only when swapped.
bool facesFitOnlySwapped(const Header& header, const Layout& layout, std::string_view data,
                         bool swap) {
  std::uint64_t offset = 0;
  for (const Element& element : header.elements) {
    if (&element == layout.face) break;
    const std::optional<std::size_t> record = recordBytes(element, layout);
    if (!record) return false;
    offset += element.count * *record;
  }
  const Element& face = *layout.face;
  for (int p = 0; p < layout.indices; ++p) {
    if (face.properties[static_cast<std::size_t>(p)].isList) return false;
    offset += sizeOf(face.properties[static_cast<std::size_t>(p)].type);
  }
  const Property& list = face.properties[static_cast<std::size_t>(layout.indices)];
  const std::size_t countBytes = sizeOf(list.countType), indexBytes = sizeOf(list.type);
  if (indexBytes == 1 || offset + countBytes > data.size()) return false;
  const std::int64_t asHeader = loadInteger(data.data() + offset, list.countType, swap);
  const std::int64_t asSwapped = loadInteger(data.data() + offset, list.countType, !swap);
  const auto inRange = [&](std::int64_t count, bool order) {
    if (count < 3 || count > 64 || offset + countBytes + count * indexBytes > data.size())
      return false;
    for (std::int64_t k = 0; k < count; ++k) {
      const std::int64_t index =
          loadInteger(data.data() + offset + countBytes + k * indexBytes, list.type, order);
      if (index < 0 || static_cast<std::uint64_t>(index) >= layout.vertex->count) return false;
    }
    return true;
  };
  return !inRange(asHeader, swap) && inRange(asSwapped, !swap);
}

std::optional<std::string> binaryMismatch(const Header& header, const Layout& layout,
                                          std::string_view data, bool swap) {
  if (facesFitOnlySwapped(header, layout, data, swap))
    return std::string("the data is in the other byte order than the header's 'format ") +
           (header.encoding == Encoding::LittleEndian ? "binary_little_endian"
                                                      : "binary_big_endian") +
           "' says: the first face's vertex indices are out of range as written, and in range "
           "byte-swapped";
  if (const auto vertices = impliedVertexCount(header, layout, data))
    return "the header announces " + std::to_string(layout.vertex->count) +
           " vertices (line " + std::to_string(layout.vertex->line) + "), but the data's " +
           std::to_string(data.size()) + " bytes hold " + std::to_string(*vertices) +
           " vertices and " + std::to_string(layout.face->count) + " triangles";
  return std::nullopt;
}

// ASCII: one vertex per line of its properties' numbers; a face line is a count k and k
// indices. Counts the vertex lines that follow the header.
std::optional<std::string> asciiMismatch(const Header& header, const Layout& layout,
                                         std::string_view data) {
  const Element& vertex = *layout.vertex;
  if (header.elements.front().name != "vertex" || !vertex.fixedSize()) return std::nullopt;
  const auto classify = [&](std::string_view line, bool& isVertex, bool& isFace) {
    std::size_t tokens = 0;
    bool numbers = true;
    std::int64_t first = -1;
    for (std::string_view t = text::nextToken(line); !t.empty(); t = text::nextToken(line)) {
      double value = 0;
      if (!text::parseNumber(t, value)) numbers = false;
      if (tokens == 0 && !text::parseNumber(t, first)) first = -1;
      ++tokens;
    }
    isFace = first >= 0 && static_cast<std::size_t>(first) + 1 == tokens;
    isVertex = numbers && tokens == vertex.properties.size() && !isFace;
  };
  text::LineScanner lines(data, header.dataLine);
  std::string_view line;
  std::uint64_t vertexLines = 0;
  long firstOther = 0;
  bool otherIsFace = false;
  while (lines.next(line)) {
    if (text::trim(line).empty()) continue;
    bool isVertex = false, isFace = false;
    classify(line, isVertex, isFace);
    if (!isVertex) {
      firstOther = lines.lineNumber();
      otherIsFace = isFace;
      break;
    }
    ++vertexLines;
  }
  const std::string announced = "the header announces " + std::to_string(vertex.count) +
                                " vertices (line " + std::to_string(vertex.line) + ")";
  if (vertexLines > vertex.count)
    return announced + ", but " + std::to_string(vertexLines) +
           " lines of vertex data follow it: the faces are read from vertex lines";
  if (vertexLines < vertex.count && otherIsFace)
    return announced + ", but only " + std::to_string(vertexLines) +
           " lines of vertex data follow it (line " + std::to_string(firstOther) +
           " starts the faces)";
  return std::nullopt;
}

std::string counts(const Layout& layout) {
  return std::to_string(layout.vertex->count) + " vertices, " +
         std::to_string(layout.face->count) + " faces";
}

// ---- writing --------------------------------------------------------------------------------

template <class T> void store(std::string& out, std::size_t& at, T value, bool swap) {
  auto bits = std::bit_cast<
      std::conditional_t<sizeof(T) == 1, std::uint8_t,
                         std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>(value);
  if (swap) {
    if constexpr (sizeof(T) == 4) bits = __builtin_bswap32(bits);
    if constexpr (sizeof(T) == 8) bits = __builtin_bswap64(bits);
  }
  std::memcpy(out.data() + at, &bits, sizeof bits);
  at += sizeof bits;
}

void appendNumber(std::string& out, double value, bool single) {
  char buffer[32];
  const auto result = single
                          ? std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value))
                          : std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void appendInteger(std::string& out, long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

} // namespace

MeshContents readPly(std::string_view bytes, const std::string& source,
                     const MeshReadOptions& options) {
  const HeaderErrors headerErrors(source);
  if (bytes.empty()) headerErrors.fail("empty file");
  if (text::endsLinesWithCarriageReturns(bytes)) headerErrors.fail(text::carriageReturnMessage());
  const Header header = parseHeader(bytes, headerErrors);
  const Layout layout = findLayout(header, headerErrors);
  const bool ascii = header.encoding == Encoding::Ascii;
  const bool swap =
      (header.encoding == Encoding::BigEndian) != (std::endian::native == std::endian::big);
  MeshBuilder builder(source, options, ascii);

  // Refuse absurd sizes and obviously truncated files before allocating anything.
  const std::string_view data = bytes.substr(header.dataOffset);
  const std::uint64_t maxVertices = std::min<std::uint64_t>(options.limits.maxVertices, INT_MAX);
  const std::uint64_t maxFaces = std::min<std::uint64_t>(options.limits.maxFaces, INT_MAX);
  if (layout.vertex->count > maxVertices)
    headerErrors.fail("too large: " + std::to_string(layout.vertex->count) + " vertices, limit " +
                          std::to_string(maxVertices),
                      layout.vertex->line);
  if (layout.face->count > maxFaces)
    headerErrors.fail("too large: " + std::to_string(layout.face->count) + " faces, limit " +
                          std::to_string(maxFaces),
                      layout.face->line);
  std::uint64_t minimumBytes = 0;
  for (const Element& element : header.elements) {
    const std::size_t record =
        element.minimumBytes(header.encoding, &element == layout.face ? layout.indices : -1);
    if (record > 0 && element.count > (data.size() + 1) / record)
      headerErrors.fail("truncated: element '" + element.name + "' announces " +
                            std::to_string(element.count) + " instances, but the file has only " +
                            std::to_string(data.size()) + " bytes of data",
                        element.line);
    minimumBytes += element.count * record;
    if (minimumBytes > data.size() + 1) {
      if (!ascii)
        if (const auto cause = binaryMismatch(header, layout, data, swap)) headerErrors.fail(*cause);
      headerErrors.fail("truncated: the header announces more data than the file holds (" +
                        std::to_string(data.size()) + " bytes)");
    }
  }
  builder.reserve(static_cast<std::size_t>(layout.vertex->count),
                  static_cast<std::size_t>(layout.face->count));

  VertexColours colours;
  if (ascii) {
    AsciiReader in(data, header.dataLine, builder);
    try {
      for (const Element& element : header.elements)
        readElementAscii(in, element, layout, builder, colours);
    } catch (const InputError&) {
      if (const auto cause = asciiMismatch(header, layout, data))
        headerErrors.fail(*cause, layout.vertex->line);
      throw;
    }
    if (!in.atEnd()) {
      if (const auto cause = asciiMismatch(header, layout, data))
        headerErrors.fail(*cause, layout.vertex->line);
      headerErrors.fail("more data follows the last element: the header's counts (" +
                            counts(layout) + ") are lower than the data's",
                        in.line());
    }
    return builder.finish(std::move(colours));
  }
  BinaryReader in(data, swap, builder);
  try {
    for (const Element& element : header.elements) {
      if (&element == layout.vertex)
        readVerticesBinary(in, layout, builder, colours);
      else if (&element == layout.face)
        readFacesBinary(in, layout, builder);
      else
        skipElementBinary(in, element, builder);
    }
  } catch (const InputError&) {
    if (const auto cause = binaryMismatch(header, layout, data, swap)) headerErrors.fail(*cause);
    throw;
  }
  const std::size_t trailing = in.remaining();
  const std::optional<std::size_t> faceRecord = recordBytes(*layout.face, layout);
  if (trailing > 0 && (!faceRecord || trailing >= *faceRecord)) {
    if (const auto cause = binaryMismatch(header, layout, data, swap)) headerErrors.fail(*cause);
    headerErrors.fail(std::to_string(trailing) + " bytes follow the last element: the header's "
                      "counts (" + counts(layout) + ") are lower than the data's");
  }
  MeshContents contents = builder.finish(std::move(colours));
  if (trailing > 0)
    contents.report.warnings.push_back("ignored " + std::to_string(trailing) +
                                       " bytes after the last element");
  return contents;
}

std::string encodePly(const TriangleMesh& mesh, const MeshWriteOptions& options) {
  const VertexColours* colours = options.colours;
  const Vertices* normals = options.normals;
  const bool single = options.singlePrecision;
  const char* scalar = single ? "float" : "double";
  std::string header = "ply\nformat ";
  header += !options.binary     ? "ascii"
            : options.bigEndian ? "binary_big_endian"
                                : "binary_little_endian";
  header += " 1.0\ncomment written by Mensura " MENSURA_VERSION "\n";
  for (const std::string& comment : unitComments(options))
    header += "comment " + comment + "\n";
  header += "element vertex " + std::to_string(mesh.vertexCount()) + "\n";
  for (const char* axis : {"x", "y", "z"})
    header += std::string("property ") + scalar + " " + axis + "\n";
  if (normals)
    for (const char* axis : {"nx", "ny", "nz"})
      header += std::string("property ") + scalar + " " + axis + "\n";
  if (colours) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  header += "element face " + std::to_string(mesh.faceCount()) + "\n";
  header += "property list uchar int vertex_indices\nend_header\n";

  const auto n = static_cast<std::size_t>(mesh.vertexCount());
  const auto f = static_cast<std::size_t>(mesh.faceCount());
  std::string body = std::move(header);
  if (options.binary) {
    const bool swap = options.bigEndian != (std::endian::native == std::endian::big);
    const std::size_t vertexBytes = (normals ? 6 : 3) * (single ? 4 : 8) + (colours ? 3 : 0);
    std::size_t at = body.size();
    body.resize(at + n * vertexBytes + f * 13);
    const auto storeRow = [&](const Vertices& rows, std::size_t v) {
      for (int k = 0; k < 3; ++k) {
        const double value = rows(static_cast<Eigen::Index>(v), k);
        if (single)
          store(body, at, static_cast<float>(value), swap);
        else
          store(body, at, value, swap);
      }
    };
    for (std::size_t v = 0; v < n; ++v) {
      storeRow(mesh.vertices, v);
      if (normals) storeRow(*normals, v);
      if (colours)
        for (int k = 0; k < 3; ++k)
          store(body, at, (*colours)(static_cast<Eigen::Index>(v), k), false);
    }
    for (std::size_t t = 0; t < f; ++t) {
      store(body, at, std::uint8_t{3}, false);
      for (int k = 0; k < 3; ++k)
        store(body, at, mesh.faces(static_cast<Eigen::Index>(t), k), swap);
    }
  } else {
    body.reserve(body.size() + n * (single ? 40 : 64) * (normals ? 2 : 1) + f * 24);
    for (std::size_t v = 0; v < n; ++v) {
      for (int k = 0; k < 3; ++k) {
        if (k > 0) body += ' ';
        appendNumber(body, mesh.vertices(static_cast<Eigen::Index>(v), k), single);
      }
      if (normals)
        for (int k = 0; k < 3; ++k) {
          body += ' ';
          appendNumber(body, (*normals)(static_cast<Eigen::Index>(v), k), single);
        }
      if (colours)
        for (int k = 0; k < 3; ++k) {
          body += ' ';
          appendInteger(body, (*colours)(static_cast<Eigen::Index>(v), k));
        }
      body += '\n';
    }
    for (std::size_t t = 0; t < f; ++t) {
      body += '3';
      for (int k = 0; k < 3; ++k) {
        body += ' ';
        appendInteger(body, mesh.faces(static_cast<Eigen::Index>(t), k));
      }
      body += '\n';
    }
  }
  return body;
}

void writePly(std::ostream& out, const TriangleMesh& mesh, const MeshWriteOptions& options) {
  const std::string bytes = encodePly(mesh, options);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); // one write: no regrowth
}

} // namespace mensura
