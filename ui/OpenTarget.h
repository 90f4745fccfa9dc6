#pragma once
// What a path handed to the designer is, whether given on its command line (`mensura FILE`, as
// the desktop's file managers start it) or dropped onto its window: a training-set folder (or
// its manifest.json), a model file, a design, or a mesh to compare the body with.

#include <QString>

namespace mensura::ui {

enum class OpenKind { TrainingSet, Model, Design, ReferenceMesh, Unknown };

struct OpenTarget {
  OpenKind kind = OpenKind::Unknown;
  QString path; // for a set, its folder
};

// path: in, a local path. Looks at the file system: a folder is a set if it holds manifest.json.
OpenTarget classifyOpenTarget(const QString& path);

// "a training-set folder", "a model", ... for messages.
QString describe(OpenKind kind);

} // namespace mensura::ui
