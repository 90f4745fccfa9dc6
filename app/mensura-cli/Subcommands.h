#pragma once
// Every subcommand of mensura-cli: one file each, thin (parse, call core, print).
// Each takes the arguments after the subcommand name and returns the exit code.

namespace mensura::cli {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);
};

int runMeasure(int argc, char** argv);
int runBench(int argc, char** argv);
int runImportMakeHuman(int argc, char** argv);
int runTrain(int argc, char** argv);
int runPredict(int argc, char** argv);
int runEval(int argc, char** argv);
int runSynth(int argc, char** argv);
int runManikins(int argc, char** argv);
int runConvert(int argc, char** argv);
int runMeasurements(int argc, char** argv);
#ifdef MENSURA_CLI_HAS_RENDER
int runRender(int argc, char** argv);
#endif

inline constexpr Subcommand subcommands[] = {
    {"measure", "measure a mesh with a training set's measurements, or one ad-hoc circumference",
     runMeasure},
    {"bench", "time the core: loading, measuring, predicting (medians)", runBench},
    {"import-makehuman", "write a training set of adults from MakeHuman's CC0 body and targets",
     runImportMakeHuman},
    {"synth", "write the built-in training population (synthetic bodies sampled from ANSUR II)",
     runSynth},
    {"train", "build a model (PCA shape space, feature analysis) from a training set", runTrain},
    {"predict", "predict a body from measurements (JSON or ANSUR CSV rows) with a model",
     runPredict},
    {"manikins", "the boundary manikins of a population: bodies on a coverage ellipsoid, meshes + CSV",
     runManikins},
    {"eval", "reproduce the paper's experiments: protocols x methods, JSON/Markdown tables, plots",
     runEval},
    {"measurements", "list the measurements (name, label, kind, ANSUR II column, ISO names)",
     runMeasurements},
    {"convert", "write a mesh in another format, unit or up axis (.obj .ply .stl .glb)",
     runConvert},
#ifdef MENSURA_CLI_HAS_RENDER
    {"render", "render meshes offscreen to a PNG (views side by side; needs an X display)",
     runRender},
#endif
};

} // namespace mensura::cli
