// mensura-cli bench --suite NAME: the speed figures of the issues, as medians.
// Each suite lives in its own Bench<Suite>.cpp and is listed here.

#include "CommandLine.h"
#include "Subcommands.h"

#include <iostream>
#include <string>

namespace mensura::cli {

int runBenchMeasure(int argc, char** argv); // BenchMeasure.cpp
int runBenchLoad(int argc, char** argv);    // BenchLoad.cpp
int runBenchMeshIo(int argc, char** argv);  // BenchMeshIo.cpp
int runBenchPipeline(int argc, char** argv); // BenchPipeline.cpp
int runBenchMakeHuman(int argc, char** argv); // BenchMakeHuman.cpp
int runBenchReal(int argc, char** argv);      // BenchReal.cpp
int runBenchMass(int argc, char** argv);      // BenchMass.cpp

namespace {
struct Suite {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);
};

constexpr Suite suites[] = {
    {"load", "load a registered training set (300 x 30k synthetic by default)", runBenchLoad},
    {"measure", "measureAll, linearise and gradient per measurement kind", runBenchMeasure},
    {"mesh-io", "read and write OBJ/PLY: file, parse, validate, encode, atomic write", runBenchMeshIo},
    {"pipeline", "predict: feature analysis, stage 1, stage 2 against mesh size and measurements",
     runBenchPipeline},
    {"makehuman", "import-makehuman: load, morph and measure N subjects, then write the set",
     runBenchMakeHuman},
    {"real", "real people (ANSUR II rows) through the built-in model of their sex: errors, "
             "plausibility, seconds per body; --sweep: each slider alone at its ends",
     runBenchReal},
    {"mass", "body weight on real people: the density calibration and the 1 % goal on ANSUR II "
             "rows of each sex", runBenchMass},
};
} // namespace

int runBench(int argc, char** argv) {
  if (argc >= 1 && std::string(argv[0]) == "--version") {
    std::cout << versionLine();
    return 0;
  }
  std::string names;
  for (const Suite& s : suites) names += std::string(names.empty() ? "" : "|") + s.name;
  if (argc < 2 || std::string(argv[0]) != "--suite") {
    std::cout << "Usage: mensura-cli bench --suite " << names
              << " [suite options]   (mensura-cli bench --suite NAME --help)\nSuites:\n";
    for (const Suite& s : suites) std::cout << "  " << s.name << ": " << s.summary << "\n";
    return argc >= 1 && std::string(argv[0]) == "--help" ? 0 : 2;
  }
  for (const Suite& s : suites)
    if (s.run && argv[1] == std::string(s.name)) return s.run(argc - 2, argv + 2);
  throw UsageError("unknown suite '" + std::string(argv[1]) + "'; suites: " + names);
}

} // namespace mensura::cli
