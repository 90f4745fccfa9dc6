#pragma once
// The fuzz targets: one function per input format, fed arbitrary bytes. A target returns
// normally when the code under test reads the input or refuses it with an InputError, and the
// checks on what it read hold. Anything else that escapes (another exception, a failed check,
// a sanitizer report, a hang) is a defect.
//
// libFuzzer calls each through LLVMFuzzerTestOneInput (one executable per target, built with
// --preset fuzz, run by tools/fuzz.sh); FuzzReplayTest calls them all directly in the normal
// build, on the seed files and the regression inputs in tests/fuzz/corpus/<target>/.

#include <string_view>

namespace mensura::fuzz {

void fuzzObj(std::string_view bytes);                 // FuzzObj.cpp: readObj
void fuzzPly(std::string_view bytes);                 // FuzzPly.cpp: readPly
void fuzzOffStl(std::string_view bytes);              // FuzzOffStl.cpp: readOff, readStl
void fuzzTrainingSetManifest(std::string_view bytes); // FuzzTrainingSetManifest.cpp
void fuzzJson(std::string_view bytes);                // FuzzJson.cpp: JSON, measurement definitions
void fuzzCsv(std::string_view bytes);                 // FuzzCsv.cpp: CsvTable
void fuzzModelFile(std::string_view bytes);           // FuzzModelFile.cpp: decodeModel

} // namespace mensura::fuzz
