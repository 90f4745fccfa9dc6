#pragma once
// Loads a model off the GUI thread, with progress: the built-in population of one sex or both
// (generated, then trained), a training-set folder (loaded, then trained), MakeHuman bodies
// imported from a MakeHuman 1.x data folder (then trained) or a model file. Trained models are
// cached (core/io/ModelFile) under the cache folder, keyed by the source, so a second start is
// instant; a training set's key is a hash of its files' content. A newer load cancels the
// running one. Errors come back as one line naming the file and the reason. Every signal is
// emitted on the loader's own (GUI) thread, and none of a cancelled or superseded load's.

#include "core/population/synthetic/SyntheticPopulation.h"
#include "ui/DesignSession.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <thread>

namespace mensura::ui {

struct ModelSource {
  enum class Kind { BuiltIn, TrainingSet, ModelFile, MakeHuman };
  Kind kind = Kind::BuiltIn;
  QString path; // the folder or file; empty for BuiltIn
  synth::SexMix sex = synth::SexMix::Mixed; // BuiltIn only
  QString describe() const;
  // The ANSUR II group its sliders' percentiles refer to (Mixed unless a built-in of one sex).
  AnsurGroup ansurGroup() const;
  friend bool operator==(const ModelSource&, const ModelSource&) = default;
};

// MakeHuman imports: this many adults, women and men alternately, seed 1.
inline constexpr int makeHumanSubjects = 100;

class ModelLoader : public QObject {
  Q_OBJECT
public:
  explicit ModelLoader(QObject* parent = nullptr);
  ~ModelLoader() override; // cancels and joins

  // Where trained models are cached; empty disables the cache.
  void setCacheDirectory(const QString& dir) { cacheDir_ = dir; }

  void load(const ModelSource& source);
  void cancel();
  // From load() until its loaded or failed signal has been emitted, or until cancel(): there is
  // no moment at which neither a model is pending nor its result delivered.
  bool busy() const { return busy_; }

  // The cache file a source would use (empty when there is no cache or no stable key). For a
  // training set it reads the manifest and every file it names (their content is the key), so
  // it throws InputError as readTrainingSetManifest and the file reads do.
  QString cacheFile(const ModelSource& source) const { return cacheFileIn(cacheDir_, source); }

  // Removes the built-in population's other cached models of the same sex beside `kept` (each
  // version of the generator or of Mensura has its own key, and each file is ~70 MB); the other
  // sexes' and the training sets' caches stay, as several can be in use. kept: in, the cache
  // file just written.
  static void removeStaleBuiltInCaches(const QString& kept);

signals:
  void progress(QString step, int done, int total);
  void loaded(std::shared_ptr<const mensura::ui::LoadedModel> model, bool fromCache);
  void failed(QString message);

private:
  static QString cacheFileIn(const QString& cacheDir, const ModelSource& source);
  void run(ModelSource source, QString cacheDir, CancellationToken cancel, unsigned generation);
  // Runs `emitSignal` on the loader's thread unless a later load() or cancel() came first;
  // `finished` ends the load (busy() turns false just before the signal).
  void post(unsigned generation, bool finished, std::function<void()> emitSignal);

  QString cacheDir_;
  std::thread thread_;
  std::optional<CancellationSource> cancel_;
  unsigned generation_ = 0; // the current load's number; the GUI thread's alone
  bool busy_ = false;
};

} // namespace mensura::ui

Q_DECLARE_METATYPE(std::shared_ptr<const mensura::ui::LoadedModel>)
