// mensura: the designer. Options for automation (screenshots, latency runs) are handled by
// ui/Automation; this file only parses the command line.
#include "ui/Automation.h"
#include "ui/BuiltInPopulation.h"
#include "ui/MainWindow.h"
#include "ui/OpenTarget.h"
#include "ui/SurfaceFormat.h"

#include <QApplication>
#include <QCommandLineParser>

#include <cstdio>

using namespace mensura;

int main(int argc, char** argv) {
  QStringList arguments;
  for (int i = 0; i < argc; ++i)
    arguments << QString::fromLocal8Bit(argv[i]);

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Mensura: design realistic 3D human bodies from anthropometric measurements.");
  const QCommandLineOption help({"h", "help"}, "Show this help.");
  const QCommandLineOption version("version", "Print the version.");
  const QCommandLineOption set(
      "set", "Open a training-set folder (default: the built-in population).", "DIR");
  const QCommandLineOption model("model", "Open a trained model file (.mensura-model).", "FILE");
  const QCommandLineOption design("design", "Open a saved design (.json).", "FILE");
  const QCommandLineOption reference(
      "reference", "A mesh of the same topology to compare with (colour map 'reference').", "FILE");
  const QCommandLineOption screenshot(
      "screenshot", "Once the prediction is final, save the 3D view as PNG.", "PNG");
  const QCommandLineOption windowShot(
      "window-screenshot", "Once the prediction is final, save the whole window as PNG.", "PNG");
  const QCommandLineOption quit("quit",
                                "Exit after the screenshots (exit code 0, or 1 after an error).");
  // --colors: the American spelling, accepted too.
  const QCommandLineOption colours(
      {"colours", "colors"}, "Colour map: none, mean, reference or displacement (default: none).",
      "MAP");
  const QCommandLineOption overlays("overlays", "Measurement overlays: on or off (default: on).",
                                    "on|off");
  const QCommandLineOption view("view", "Camera: front, side, back or top (default: front).",
                                "VIEW");
  const QCommandLineOption unit("unit", "Unit: mm, cm or in (default: the last one used, else cm).",
                                "UNIT");
  const QCommandLineOption size("size", "Window size in pixels (default: the last one used).",
                                "WxH");
  const QCommandLineOption noCache("no-cache", "Train again instead of using the cached model.");
  const QCommandLineOption sex(
      "sex", "The built-in population: female, male or mixed (default: the last one chosen).",
      "SEX");
  const QCommandLineOption latency(
      "measure-latency",
      "Move sliders N times, print the slider-to-frame latencies (JSON, medians) and exit.", "N");
  parser.addOptions({help, version, set, model, design, reference, screenshot, windowShot, quit,
                     colours, overlays, view, unit, size, noCache, sex, latency});
  parser.addPositionalArgument(
      "FILE", "A design, a model, a training-set folder or a mesh to compare with (as --design, "
              "--model, --set or --reference).",
      "[FILE]");
  if (!parser.parse(arguments)) {
    std::fprintf(stderr, "mensura: %s\n%s", qPrintable(parser.errorText()),
                 qPrintable(parser.helpText()));
    return 2;
  }
  if (parser.isSet(help)) {
    std::printf("%s", qPrintable(parser.helpText().replace("<executable_name>", "mensura")));
    return 0;
  }
  if (parser.isSet(version)) {
    std::printf("mensura %s\n", MENSURA_VERSION);
    return 0;
  }
  const auto fail = [](const QString& message) {
    std::fprintf(stderr, "mensura: %s\n", qPrintable(message));
    return 2;
  };

  if (parser.isSet(set) && parser.isSet(model))
    return fail("give either --set DIR or --model FILE, not both (each chooses the population)");

  ui::StartupOptions options;
  options.set = parser.value(set);
  options.model = parser.value(model);
  options.design = parser.value(design);
  options.referenceMesh = parser.value(reference);
  options.screenshot = parser.value(screenshot);
  options.windowScreenshot = parser.value(windowShot);
  options.quit = parser.isSet(quit);
  options.noCache = parser.isSet(noCache);
  if (parser.isSet(colours)) {
    options.colourMap = ui::colourMapFromString(parser.value(colours));
    if (!options.colourMap) return fail("--colours must be none, mean, reference or displacement");
  }
  if (const QStringList files = parser.positionalArguments(); !files.isEmpty()) {
    if (files.size() > 1) return fail("give one FILE (a design, model, set folder or mesh)");
    const ui::OpenTarget target = ui::classifyOpenTarget(files.front());
    QString* slot = nullptr;
    switch (target.kind) {
    case ui::OpenKind::TrainingSet:
      slot = &options.set;
      break;
    case ui::OpenKind::Model:
      slot = &options.model;
      break;
    case ui::OpenKind::Design:
      slot = &options.design;
      break;
    case ui::OpenKind::ReferenceMesh:
      slot = &options.referenceMesh;
      break;
    case ui::OpenKind::Unknown:
      return fail(files.front() + ": not a design, a model, a training-set folder or a mesh");
    }
    if (!slot->isEmpty())
      return fail(files.front() + " is " + ui::describe(target.kind) +
                  ", and an option already names one");
    *slot = target.path;
  }
  if (parser.isSet(overlays)) {
    if (parser.value(overlays) != "on" && parser.value(overlays) != "off")
      return fail("--overlays must be on or off");
    options.overlays = parser.value(overlays) == "on";
  }
  if (parser.isSet(view)) {
    options.view = render::viewFromString(parser.value(view).toStdString());
    if (!options.view) return fail("--view must be front, side, back or top");
  }
  if (parser.isSet(unit)) {
    options.unit = tapeUnitFromString(parser.value(unit).toStdString());
    if (!options.unit) return fail("--unit must be mm, cm or in");
  }
  QSize windowSize;
  if (parser.isSet(size)) {
    const QStringList wh = parser.value(size).split('x');
    bool okW = false, okH = false;
    if (wh.size() == 2) windowSize = QSize(wh[0].toInt(&okW), wh[1].toInt(&okH));
    if (!okW || !okH || windowSize.width() < 320 || windowSize.height() < 240)
      return fail("--size must be WIDTHxHEIGHT, at least 320x240");
  }
  if (parser.isSet(sex)) {
    options.sex = ui::sexMixFromString(parser.value(sex));
    if (!options.sex) return fail("--sex must be female, male or mixed");
  }
  if (parser.isSet(latency)) {
    bool ok = false;
    options.latencyRuns = parser.value(latency).toInt(&ok);
    if (!ok || options.latencyRuns < 1) return fail("--measure-latency needs a positive count");
  }
  if (options.colourMap == ui::ColourMap::DistanceToReference && options.referenceMesh.isEmpty())
    return fail("--colours reference needs --reference FILE");

  ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Mensura");
  QApplication::setApplicationName("mensura");
  QApplication::setApplicationVersion(MENSURA_VERSION);
  QApplication::setDesktopFileName("mensura");

  ui::MainWindow window;
  if (windowSize.isValid()) window.resize(windowSize);
  window.show();
  window.start(options);
  return app.exec();
}
