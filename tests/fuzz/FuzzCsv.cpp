// libFuzzer target: the CSV table behind the measurement imports (ANSUR II, spreadsheets).
// Checks: a table that parses has a non-empty header whose every column is found by its own
// name, one cell per column in every row, increasing row lines, and cells that either read as
// finite numbers or are refused with an InputError.

#include "core/io/CsvTable.h"
#include "tests/fuzz/FuzzSupport.h"
#include "tests/fuzz/FuzzTargets.h"

#include <cmath>
#include <optional>

namespace mensura::fuzz {

void fuzzCsv(std::string_view bytes) {
  std::optional<CsvTable> table;
  if (!readOrRefuse([&] { table.emplace(CsvTable::parse(bytes, "fuzz.csv")); })) return;
  require(table->columnCount() > 0, "a table without columns was accepted");
  for (std::size_t c = 0; c < table->columnCount(); ++c)
    require(table->findColumn(table->header()[c]) == c, "a column is not found by its name");
  for (std::size_t row = 0; row < table->rowCount(); ++row) {
    require(table->line(row) > 1 && (row == 0 || table->line(row) > table->line(row - 1)),
            "row lines do not increase");
    for (std::size_t c = 0; c < table->columnCount(); ++c) {
      table->cell(row, c);
      double value = 0.0;
      if (readOrRefuse([&] { value = table->number(row, c); }))
        require(std::isfinite(value), "a cell read as a non-finite number");
    }
  }
}

} // namespace mensura::fuzz

MENSURA_LIBFUZZER_ENTRY(mensura::fuzz::fuzzCsv)
