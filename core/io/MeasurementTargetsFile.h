#pragma once
// A designer's measurements as input to a prediction, from a file:
//
//   {"units": "mm", "values": {"stature": 1755, "chest_circumference": 1010}}
//
// "units" is one of "mm", "cm", "m", "in" (lengths are converted to mm; a body mass is always
// in kg, whatever the units); "values" names any
// subset of the model's measurements, the rest are inferred; a null value leaves it unset.
// The same reader takes what mensura-cli measure --json writes ("measurements" in place of
// "values") and a designer's design file (core/io/DesignFormat.h: its "targets", in mm), so
// that scan -> measure -> predict -> designer needs no conversion. A name may also be the ISO 8559-1
// or ISO 7250-1 term of a catalogue measurement, in any case and spacing ("hip girth",
// "Inside-leg length"); a term for both sides ("foot length") sets both. Or from one row of an ANSUR II
// style CSV (mm, weightkg in 0.1 kg), through each measurement's ANSUR column (MeasurementDefinition::ansurColumn,
// else the catalogue's in core/model/BodyMeasurements.h); a blank cell leaves it unset.
//
// Every error is one InputError line naming the file (and the line): an unknown measurement
// (with the list of valid names), a value that is not a number, not positive, absurd (over
// 3 m, or far outside the training range when the statistics are given), unknown units.

#include "core/common/Limits.h"
#include "core/fit/Prediction.h"
#include "core/io/CsvTable.h"
#include "core/io/Json.h"
#include "core/measure/MeasurementDefinition.h"
#include "core/model/Model.h"
#include "core/model/TargetRange.h"

#include <filesystem>

namespace mensura {

// The measurements of `set` that a targets file's key names: the measurement of that name, or
// those the ISO term or alias names (core/model/BodyMeasurements.h). Empty: none.
std::vector<int> measurementsNamed(const std::string& name, const MeasurementSet& set);

// Whether doc is a measurements file rather than a design: an object with "values" or
// "measurements" and no "format".
bool isMeasurementTargets(const JsonDocument& doc);

// statistics: in, optional: values outside acceptedTargetRange (core/model/TargetRange) are
// refused as absurd.
Targets parseMeasurementTargets(const JsonDocument& doc, const MeasurementSet& set,
                                const MeasurementStatistics* statistics = nullptr);
Targets readMeasurementTargetsFile(const std::filesystem::path& file, const MeasurementSet& set,
                                   const MeasurementStatistics* statistics = nullptr,
                                   const Limits& limits = defaultLimits);

// A targets file may say whose measurements they are: "sex": "female" | "male" | "mixed". Returns
// that, or "" when absent; throws InputError (with the line) for any other value.
std::string sexOfTargets(const JsonDocument& doc);

// The sex of a CSV row from its Gender column (ANSUR II's "Female" / "Male", any case, or F / M):
// "female", "male", or "" when the table has no such column or the cell is blank. Throws
// InputError naming the file and line for any other value.
std::string sexOfCsvRow(const CsvTable& table, std::size_t row);

// {"units":"mm","values":{...}} with the set values, in model order.
JsonValue measurementTargetsToJson(const Targets& targets, const MeasurementSet& set);

// The ANSUR II column a measurement reads in a CSV, or "" when it has none.
std::string ansurColumnOf(const MeasurementDefinition& measurement);
// A cell of that column as the measurement's value: ANSUR II records lengths in mm, as Mensura
// does, but weightkg in units of 0.1 kg (657 is 65.7 kg).
double valueFromAnsurCell(const MeasurementDefinition& measurement, double cell);

// Throws InputError naming the table unless at least one of its columns is the ANSUR column of
// a measurement of `set` (a table without any would give every row the mean body). The message
// lists the columns expected and, for a header read as one column, the separator it has.
void requireMeasurementColumns(const CsvTable& table, const MeasurementSet& set);

// row: in, 0-based data row of `table`. Throws InputError naming the file, line and column.
// A measurement whose column the table lacks is left unset.
Targets targetsFromCsvRow(const CsvTable& table, std::size_t row, const MeasurementSet& set,
                          const MeasurementStatistics* statistics = nullptr);

} // namespace mensura
