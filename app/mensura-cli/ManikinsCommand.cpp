// mensura-cli manikins: the boundary manikins of a model's population (core/model/
// BoundaryManikins.h): the bodies on the surface of the ellipsoid that holds --coverage of the
// population's Gaussian of the --key measurements, each predicted with those targets (the rest
// inferred) and written as one mesh per body, plus manikins.csv with every body's key targets
// and every measurement it achieved (mm; a weight in kg).
#include "CommandLine.h"
#include "Subcommands.h"

#include "core/eval/ManikinFamily.h"
#include "core/io/ModelFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace mensura::cli {
namespace {

std::vector<int> keyMeasurements(const Model& model, const std::string& list) {
  std::vector<int> keys;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    const int i = model.measurementSet.indexOf(name);
    if (i < 0) throw UsageError("--key: the model has no measurement '" + name + "'");
    if (std::find(keys.begin(), keys.end(), i) != keys.end())
      throw UsageError("--key names '" + name + "' twice");
    keys.push_back(i);
  }
  if (keys.empty()) throw UsageError("--key needs at least one measurement name");
  return keys;
}

} // namespace

int runManikins(int argc, char** argv) {
  CommandLine cl("mensura-cli manikins",
                 "the boundary manikins of a model's population: bodies on the coverage ellipsoid\n"
                 "of key measurements (2k axis ends or 2^k corners), one mesh each and a CSV");
  cl.option("model", "FILE", "trained model (.mensura-model) whose population to cover")
      .option("key", "A,B,...", "key measurements",
              "stature,chest_circumference,waist_circumference,buttock_circumference")
      .option("coverage", "C", "share of the population inside the ellipsoid, e.g. 0.90, 0.95, 0.99",
              "0.95")
      .option("layout", "ends|corners", "the 2k axis ends or the 2^k corners", "ends")
      .option("out-dir", "DIR", "where to write manikin-01.ply ... and manikins.csv")
      .option("format", "ply|obj", "mesh format", "ply")
      .flag("quiet", "print nothing but errors");
  if (!cl.parse(argc, argv)) return 0;
  ManikinRequest request;
  request.coverage = cl.number("coverage");
  if (!(request.coverage > 0.0 && request.coverage < 1.0))
    throw UsageError("--coverage must lie between 0 and 1");
  const std::string layout = cl.text("layout");
  if (layout != "ends" && layout != "corners")
    throw UsageError("--layout must be ends or corners, not '" + layout + "'");
  request.layout = layout == "ends" ? ManikinLayout::AxisEnds : ManikinLayout::Corners;
  const std::string format = cl.text("format");
  if (format != "ply" && format != "obj") throw UsageError("--format must be ply or obj");
  const std::string outDir = cl.required("out-dir");

  const auto model = std::make_shared<const Model>(readModel(cl.required("model")));
  request.keys = keyMeasurements(*model, cl.text("key"));
  std::vector<Manikin> manikins;
  try {
    manikins = predictManikins(Predictor(model, false), request);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what()); // e.g. corners of too many keys
  }
  writeManikins(outDir, *model, manikins, request, format);
  if (!cl.given("quiet")) {
    for (std::size_t b = 0; b < manikins.size(); ++b) {
      double worst = 0;
      for (const int i : request.keys)
        worst = std::max(worst, std::abs(manikins[b].result.measurements[std::size_t(i)].error()));
      std::printf("manikin-%02d  %-24s  largest key error %.2f mm\n", int(b + 1),
                  manikins[b].name.c_str(), worst);
    }
    std::printf("%zu manikins (%.0f %% coverage of %zu key measurements) written to %s\n",
                manikins.size(), 100 * request.coverage, request.keys.size(), outDir.c_str());
  }
  return 0;
}

} // namespace mensura::cli
