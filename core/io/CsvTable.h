#pragma once
// A CSV table with a header row, as ANSUR II and spreadsheet exports write them: comma
// separated, LF or CRLF line endings, optional RFC 4180 quoting ("a, b", "say ""hi"""), UTF-8
// or Latin-1 (the ANSUR II male file has one Latin-1 byte; a file that is not valid UTF-8 is
// read as Latin-1 and converted). Columns are found by name, ignoring ASCII case, because the
// two ANSUR files spell their first header differently (subjectid / SubjectId). Every error
// names the file, the line and the column.
//
//   const CsvTable table = CsvTable::read(path);
//   const std::size_t stature = table.column("stature");
//   for (std::size_t row = 0; row < table.rowCount(); ++row) use(table.number(row, stature));

#include "core/common/Limits.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mensura {

class CsvTable {
public:
  // text:   in, the whole file (a leading UTF-8 byte order mark is skipped)
  // source: in, the name used in messages, usually the path
  // limits: in, maxFileBytes bounds the text, maxTableCells the cells (blank lines count one)
  // Throws InputError for an empty text, a row whose cell count differs from the header's, an
  // unterminated quote, a quote inside an unquoted cell, or an empty or repeated column name.
  static CsvTable parse(std::string_view text, std::string source,
                        const Limits& limits = defaultLimits);
  static CsvTable read(const std::filesystem::path& file, const Limits& limits = defaultLimits);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t columnCount() const { return header_.size(); }
  std::size_t rowCount() const { return rowLines_.size(); } // data rows, not counting the header

  // Column index by name, ignoring ASCII case and surrounding spaces.
  std::optional<std::size_t> findColumn(std::string_view name) const;
  // The same, throwing InputError("no column \"name\"") when absent.
  std::size_t column(std::string_view name) const;

  // row: 0-based data row; column: 0-based. Unchecked indices are a programming error.
  const std::string& cell(std::size_t row, std::size_t column) const;
  // The cell as a finite number, else InputError(source, "column \"x\": ... is not a number",
  // line of that row).
  double number(std::size_t row, std::size_t column) const;
  // 1-based line in the file where the row starts (quoted cells may span lines).
  long line(std::size_t row) const { return rowLines_[row]; }

private:
  std::string source_;
  std::vector<std::string> header_;
  std::vector<std::string> cells_; // row-major, rowCount() x columnCount()
  std::vector<long> rowLines_;
};

} // namespace mensura
