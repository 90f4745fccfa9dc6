// mensura-cli render: pictures of bodies, offscreen (needs an X display; under CI use
// xvfb-run -a -s "-screen 0 1280x800x24"). Several meshes and views make a strip: one row per
// mesh, one column per view, all drawn at the same scale so the bodies can be compared.
#include "CommandLine.h"
#include "ExportFlags.h"
#include "MeshInput.h"
#include "Subcommands.h"

#include "core/common/InputError.h"
#include "core/io/MeshFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/measure/Measurer.h"
#include "render/BodyScene.h"
#include "render/ColourMaps.h"
#include "render/Snapshot.h"
#include "render/SurfaceDifference.h"

#include <iostream>
#include <sstream>
#include <stdexcept>

namespace mensura::cli {

namespace {
std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

std::pair<int, int> parseSize(const std::string& text) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || x != 'x' || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw UsageError("--size must be WIDTHxHEIGHT, each 16..8192, not '" + text + "'");
  return {w, h};
}
} // namespace

int runRender(int argc, char** argv) {
  CommandLine cl("mensura-cli render", "render meshes offscreen to a PNG (one row per mesh, one "
                                       "column per view)");
  cl.option("mesh", "FILE[,FILE...]", "meshes to draw (.obj .ply .off .stl)")
      .option("view", "VIEW[,VIEW...]", "front, side, back or top", "front")
      .option("out", "PNG", "the picture to write")
      .option("size", "WxH", "size of each tile in pixels", "600x900")
      .option("set", "DIR",
              "a training-set folder: its up/front axes, and its measurements for "
              "--overlays")
      .flag("overlays", "draw the set's measurements (coloured by their error against "
                        "--reference when given)")
      .option("up", "AXIS",
              "the body's up axis: x, y or z, optionally negated (-z); default y, "
              "or the set's")
      .option("front", "AXIS",
              "the direction the body faces (default: z for up y, -y for up z, "
              "y for up x)")
      .option("colours", "MAP", "none, or reference: signed distance to --reference", "none")
      .alias("colors", "colours")
      .option("reference", "FILE", "a mesh of the same topology, for --colours reference")
      .option("range", "MM", "half range of the colour map in mm (default: from the data)")
      .option("unit", "UNIT", "unit of the colour map's scalar bar: mm, cm or in", "mm");
  if (!cl.parse(argc, argv)) return 0;

  const std::vector<std::string> meshPaths = splitList(cl.required("mesh"));
  if (meshPaths.empty()) throw UsageError("--mesh needs at least one file");
  std::vector<render::View> views;
  for (const std::string& v : splitList(cl.text("view"))) {
    const auto view = render::viewFromString(v);
    if (!view) throw UsageError("--view must be front, side, back or top, not '" + v + "'");
    views.push_back(*view);
  }
  if (views.empty()) throw UsageError("--view needs at least one view");
  const auto [width, height] = parseSize(cl.text("size"));
  // A strip is for looking at: past these it is unreadable, and its memory (3 bytes a pixel)
  // and time grow without use.
  constexpr std::size_t maxTiles = 64;
  constexpr double maxPixels = 100e6;
  const std::size_t tileCount = meshPaths.size() * views.size();
  if (tileCount > maxTiles)
    throw UsageError(std::to_string(tileCount) + " tiles (" + std::to_string(meshPaths.size()) +
                     (meshPaths.size() == 1 ? " mesh x " : " meshes x ") +
                     std::to_string(views.size()) + (views.size() == 1 ? " view" : " views") +
                     "), more than the limit of " + std::to_string(maxTiles) +
                     "; render them in several pictures");
  if (double(tileCount) * width * height > maxPixels)
    throw UsageError("the picture would have " + std::to_string(tileCount) + " tiles of " +
                     std::to_string(width) + "x" + std::to_string(height) +
                     " pixels, more than the limit of 100 million pixels; choose a smaller --size");
  std::optional<TrainingSet> set;
  if (cl.given("set")) {
    TrainingSetLoadOptions options;
    options.loadSubjects = false; // axes and measurement definitions only
    set = loadTrainingSet(cl.text("set"), options);
  }
  if (cl.given("overlays") && !set) throw UsageError("--overlays needs --set DIR");
  const Eigen::Vector3d up = set && !cl.given("up")
                                 ? set->measurementSet.up
                                 : signedAxisOption(cl.given("up") ? cl.text("up") : "y", "up");
  Eigen::Vector3d front;
  if (set && !cl.given("front") && !cl.given("up")) {
    front = set->measurementSet.front;
  } else if (cl.given("front")) {
    front = signedAxisOption(cl.text("front"), "front");
  } else {
    front = up.cwiseAbs().y() > 0   ? Eigen::Vector3d::UnitZ()
            : up.cwiseAbs().z() > 0 ? Eigen::Vector3d(-Eigen::Vector3d::UnitY())
                                    : Eigen::Vector3d::UnitY();
  }
  if (std::abs(up.dot(front)) > 1e-9) throw UsageError("--up and --front must be different axes");
  const auto unit = tapeUnitFromString(cl.text("unit"));
  if (!unit) throw UsageError("--unit must be mm, cm or in, not '" + cl.text("unit") + "'");
  const std::string colours = cl.text("colours");
  if (colours != "none" && colours != "reference")
    throw UsageError("--colours must be none or reference, not '" + colours + "'");
  if (colours == "reference" && !cl.given("reference"))
    throw UsageError("--colours reference needs --reference FILE");
  if (cl.given("range") && !(cl.number("range") > 0)) throw UsageError("--range must be positive");

  std::vector<TriangleMesh> meshes;
  std::vector<MeshReadReport> reports(meshPaths.size() + 1);
  Eigen::AlignedBox3d frame;
  for (const std::string& path : meshPaths) {
    meshes.push_back(readMesh(path, {}, &reports[meshes.size()]));
    for (Eigen::Index i = 0; i < meshes.back().vertices.rows(); ++i)
      frame.extend(meshes.back().vertices.row(i).transpose());
  }
  std::optional<TriangleMesh> reference;
  if (colours == "reference") reference = readMesh(cl.text("reference"), {}, &reports.back());

  // One colour range for every row, so that the same colour means the same distance.
  std::vector<Eigen::VectorXd> distances;
  double range = cl.given("range") ? cl.number("range") : 0.0;
  if (reference) {
    double largest = 0.0;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      if (reference->vertexCount() != meshes[m].vertexCount())
        throw InputError(cl.text("reference"), "has " + std::to_string(reference->vertexCount()) +
                                                   " vertices, " + meshPaths[m] + " has " +
                                                   std::to_string(meshes[m].vertexCount()) +
                                                   ": not the same topology");
      distances.push_back(
          render::signedDistance(meshes[m].vertices, reference->vertices, reference->faces));
      largest = std::max(largest, render::symmetricRange(distances.back(), 0.5));
    }
    if (range <= 0) range = render::niceNumberAbove(largest);
  }

  std::optional<Measurer> measurer;
  if (cl.given("overlays")) {
    for (std::size_t m = 0; m < meshes.size(); ++m) // the set's measurements need its topology
      requireTemplateTopology(meshPaths[m], meshes[m], set->templateMesh,
                              "the template of " + cl.text("set"));
    measurer.emplace(set->templateMesh.faces, set->measurementSet);
  }

  // Every input is checked; now what was odd about them, and the display (OffscreenWindow says
  // why there is none, where VTK would abort the process).
  for (std::size_t m = 0; m < meshPaths.size(); ++m)
    printMeshWarnings("render", meshPaths[m], reports[m]);
  if (reference) printMeshWarnings("render", cl.text("reference"), reports.back());
  render::OffscreenWindow window;
  render::BodyScene scene;
  scene.setAxes(up, front);
  std::vector<render::Image> tiles;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    scene.setMesh(meshes[m].vertices, meshes[m].faces);
    if (measurer) {
      std::vector<render::MeasurementOverlay> overlays;
      for (int k = 0; k < measurer->count(); ++k) {
        render::MeasurementOverlay o{k, measurer->linearise(k, meshes[m].vertices), std::nullopt};
        if (reference)
          o.errorMm = o.linearisation.value - measurer->measure(k, reference->vertices);
        overlays.push_back(std::move(o));
      }
      scene.setOverlays(std::move(overlays));
    }
    if (reference) {
      scene.setColourMap(distances[m], "Signed distance", *unit, range);
      if (const int bad = scene.nonFiniteColourValues())
        std::cerr << "mensura-cli render: " << meshPaths[m] << ": " << bad
                  << " vertices have no finite distance (drawn grey)\n";
    }
    for (const render::View view : views) {
      scene.setView(view, double(width) / height, frame);
      tiles.push_back(window.render(scene, width, height));
    }
  }
  const render::Image strip = render::tileImages(tiles, static_cast<int>(views.size()));
  render::writePng(strip, cl.required("out"));
  std::cout << "wrote " << cl.text("out") << " (" << strip.width << "x" << strip.height << ")\n";
  return 0;
}

} // namespace mensura::cli
