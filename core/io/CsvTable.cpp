#include "core/io/CsvTable.h"

#include "core/common/InputError.h"
#include "core/io/FileBytes.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace mensura {
namespace {

bool isValidUtf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    std::size_t length = 1;
    unsigned code = c;
    if (c < 0x80) {
      ++i;
      continue;
    }
    if (c >= 0xC2 && c <= 0xDF)
      length = 2, code = c & 0x1F;
    else if (c >= 0xE0 && c <= 0xEF)
      length = 3, code = c & 0x0F;
    else if (c >= 0xF0 && c <= 0xF4)
      length = 4, code = c & 0x07;
    else
      return false;
    if (i + length > s.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      const unsigned char next = static_cast<unsigned char>(s[i + k]);
      if ((next & 0xC0) != 0x80) return false;
      code = (code << 6) | (next & 0x3F);
    }
    if ((length == 3 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) ||
        (length == 4 && (code < 0x10000 || code > 0x10FFFF)))
      return false;
    i += length;
  }
  return true;
}

std::string latin1ToUtf8(std::string_view s) {
  std::string out;
  out.reserve(s.size() + s.size() / 16);
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out += ch;
    } else {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

// Splits the text into records of cells, following RFC 4180 quoting.
class CsvScanner {
public:
  CsvScanner(std::string_view text, const std::string& source, std::size_t maxCells)
      : text_(text), source_(source), maxCells_(maxCells) {}

  bool atEnd() const { return pos_ >= text_.size(); }
  long line() const { return line_; }

  // The next record's cells; the line it starts on is line() before the call.
  std::vector<std::string> record() {
    std::vector<std::string> cells;
    for (;;) {
      if (++cellCount_ > maxCells_)
        throw InputError(source_,
                         "has more than " + std::to_string(maxCells_) +
                             " cells, the limit for a table",
                         line_);
      cells.push_back(cell());
      if (atEnd()) return cells;
      const char c = text_[pos_];
      if (c == ',') {
        ++pos_;
        continue;
      }
      // End of record: LF or CRLF (a lone CR too, as old spreadsheets write).
      ++pos_;
      if (c == '\r' && !atEnd() && text_[pos_] == '\n') ++pos_;
      ++line_;
      return cells;
    }
  }

private:
  std::string cell() {
    if (!atEnd() && text_[pos_] == '"') return quotedCell();
    const std::size_t start = pos_;
    while (!atEnd() && text_[pos_] != ',' && text_[pos_] != '\n' && text_[pos_] != '\r') {
      if (text_[pos_] == '"')
        throw InputError(source_, "a double quote inside an unquoted cell (quote the whole cell)",
                         line_);
      ++pos_;
    }
    return std::string(text_.substr(start, pos_ - start));
  }

  std::string quotedCell() {
    const long startLine = line_;
    ++pos_;
    std::string out;
    for (;;) {
      if (atEnd()) throw InputError(source_, "a quoted cell is never closed", startLine);
      const char c = text_[pos_++];
      if (c == '"') {
        if (!atEnd() && text_[pos_] == '"') {
          out += '"';
          ++pos_;
          continue;
        }
        if (!atEnd() && text_[pos_] != ',' && text_[pos_] != '\n' && text_[pos_] != '\r')
          throw InputError(source_, "text after the closing quote of a cell", line_);
        return out;
      }
      if (c == '\n') ++line_;
      out += c;
    }
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t maxCells_;
  std::size_t cellCount_ = 0; // cells read so far, blank lines included
  std::size_t pos_ = 0;
  long line_ = 1;
};

// UTF-16 (a spreadsheet's "Unicode text") and other binary data: every second byte of ASCII
// text in UTF-16 is a NUL, which no CSV holds, and which would also cut messages short.
void refuseBinary(std::string_view text, const std::string& source) {
  const bool utf16 = text.starts_with("\xFF\xFE") || text.starts_with("\xFE\xFF") ||
                     (text.size() >= 2 && (text[0] == '\0') != (text[1] == '\0'));
  if (utf16)
    throw InputError(source, "is UTF-16 text; save it as UTF-8 CSV (comma separated)");
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return;
  const long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + nul, '\n'));
  throw InputError(source,
                   "has a NUL byte (byte " + std::to_string(nul) + "): not a text CSV file", line);
}

bool isBlank(const std::vector<std::string>& record) {
  return record.size() == 1 && trim(record[0]).empty();
}

} // namespace

CsvTable CsvTable::parse(std::string_view text, std::string source, const Limits& limits) {
  if (text.size() > limits.maxFileBytes)
    throw InputError(source, "too large: " + std::to_string(text.size()) + " bytes, limit " +
                                 std::to_string(limits.maxFileBytes));
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  refuseBinary(text, source);
  std::string converted;
  if (!isValidUtf8(text)) {
    converted = latin1ToUtf8(text);
    text = converted;
  }

  CsvTable table;
  table.source_ = std::move(source);
  CsvScanner scanner(text, table.source_, limits.maxTableCells);
  while (!scanner.atEnd() && table.header_.empty()) {
    std::vector<std::string> record = scanner.record();
    if (!isBlank(record)) table.header_ = std::move(record);
  }
  if (table.header_.empty()) throw InputError(table.source_, "is empty, expected a header row");
  for (std::size_t c = 0; c < table.header_.size(); ++c) {
    const std::string_view name = trim(table.header_[c]);
    if (name.empty())
      throw InputError(table.source_, "column " + std::to_string(c + 1) + " has no name", 1);
    for (std::size_t k = 0; k < c; ++k)
      if (equalsIgnoringCase(trim(table.header_[k]), name))
        throw InputError(table.source_, "column name \"" + std::string(name) + "\" appears twice",
                         1);
  }

  while (!scanner.atEnd()) {
    const long line = scanner.line();
    std::vector<std::string> record = scanner.record();
    if (isBlank(record)) continue; // blank lines, e.g. a final empty line
    if (record.size() != table.header_.size())
      throw InputError(table.source_,
                       "has " + std::to_string(record.size()) + " cells, the header has " +
                           std::to_string(table.header_.size()),
                       line);
    for (std::string& cell : record)
      table.cells_.push_back(std::move(cell));
    table.rowLines_.push_back(line);
  }
  return table;
}

CsvTable CsvTable::read(const std::filesystem::path& file, const Limits& limits) {
  return parse(readFileBytes(file, limits.maxFileBytes), file.string(), limits);
}

std::optional<std::size_t> CsvTable::findColumn(std::string_view name) const {
  const std::string_view wanted = trim(name);
  for (std::size_t c = 0; c < header_.size(); ++c)
    if (equalsIgnoringCase(trim(header_[c]), wanted)) return c;
  return std::nullopt;
}

std::size_t CsvTable::column(std::string_view name) const {
  if (const auto c = findColumn(name)) return *c;
  throw InputError(source_, "has no column \"" + std::string(name) + "\"", 1);
}

const std::string& CsvTable::cell(std::size_t row, std::size_t column) const {
  return cells_.at(row * header_.size() + column);
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string_view text = trim(cell(row, column));
  const std::string where = "column \"" + std::string(trim(header_[column])) + "\": ";
  if (text.empty())
    throw InputError(source_, where + "the cell is empty, expected a number", line(row));
  // from_chars rejects a leading '+', which spreadsheets sometimes write.
  const std::string_view digits = text.front() == '+' ? text.substr(1) : text;
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc{} || end != digits.data() + digits.size() || !std::isfinite(value))
    throw InputError(source_, where + "\"" + std::string(text) + "\" is not a number", line(row));
  return value;
}

} // namespace mensura
