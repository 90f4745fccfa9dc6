#include "ui/ModelLoader.h"

#include "core/common/InputError.h"
#include "core/io/FileBytes.h"
#include "core/io/ModelFile.h"
#include "core/io/TrainingSetFile.h"
#include "core/model/Training.h"
#include "core/population/BodySize.h"
#include "core/population/makehuman/MakeHumanImporter.h"
#include "core/population/BuiltInPopulation.h"
#include "ui/BuiltInPopulation.h"

#include <QCryptographicHash>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstring>

#include <unistd.h>

namespace mensura::ui {

QString ModelSource::describe() const {
  switch (kind) {
  case Kind::BuiltIn:
    return QObject::tr("the built-in population (%1)").arg(ui::describe(sex));
  case Kind::MakeHuman:
    return QObject::tr("MakeHuman bodies from %1").arg(QDir::toNativeSeparators(path));
  case Kind::TrainingSet:
    return QDir::toNativeSeparators(path);
  case Kind::ModelFile:
    return QDir::toNativeSeparators(path);
  }
  return {};
}

AnsurGroup ModelSource::ansurGroup() const {
  if (kind != Kind::BuiltIn) return AnsurGroup::Mixed;
  return sex == synth::SexMix::Female ? AnsurGroup::Female
         : sex == synth::SexMix::Male ? AnsurGroup::Male
                                      : AnsurGroup::Mixed;
}

ModelLoader::ModelLoader(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<const mensura::ui::LoadedModel>>();
}

ModelLoader::~ModelLoader() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

void ModelLoader::cancel() {
  if (cancel_) cancel_->cancel();
  ++generation_; // what the cancelled load still posts is dropped
  busy_ = false;
}

void ModelLoader::post(unsigned generation, bool finished, std::function<void()> emitSignal) {
  QMetaObject::invokeMethod(
      this,
      [this, generation, finished, emitSignal = std::move(emitSignal)] {
        if (generation != generation_) return;
        if (finished) busy_ = false;
        emitSignal();
      },
      Qt::QueuedConnection);
}

void ModelLoader::removeStaleBuiltInCaches(const QString& kept) {
  const QFileInfo keep(kept);
  QDir dir = keep.absoluteDir();
  // "builtin-<sex>-<key>.mensura-model": the same sex's older keys.
  const QString prefix = keep.fileName().section('-', 0, 1) + "-";
  for (const QFileInfo& f : dir.entryInfoList({prefix + "*" + modelFileExtension}, QDir::Files))
    if (f.fileName() != keep.fileName()) QFile::remove(f.absoluteFilePath());
}

namespace {

// Adds the bytes of `file` to `hash`, a block at a time.
void addFile(QCryptographicHash& hash, const std::filesystem::path& file) {
  const ReadableFile opened(file); // refuses a FIFO or a folder instead of blocking on it
  QByteArray block(1 << 20, Qt::Uninitialized);
  for (;;) {
    const ssize_t n = ::read(opened.descriptor(), block.data(), static_cast<std::size_t>(block.size()));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(file.string(), std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) break;
    hash.addData(QByteArrayView(block.constData(), n));
  }
}

} // namespace

QString ModelLoader::cacheFileIn(const QString& cacheDir, const ModelSource& source) {
  if (cacheDir.isEmpty() || source.kind == ModelSource::Kind::ModelFile) return {};
  // The built-in model's file is the one `mensura-cli predict` makes and reads: one build for
  // both.
  if (source.kind == ModelSource::Kind::BuiltIn)
    return QString::fromStdString(builtInModelCacheFile(cacheDir.toStdString(), source.sex).string());
  QCryptographicHash hash(QCryptographicHash::Sha1);
  hash.addData(QByteArray(MENSURA_VERSION));
  if (source.kind == ModelSource::Kind::MakeHuman) {
    // MakeHuman's data folder is large and never edited in place: its files' sizes and times.
    hash.addData(QString("makehuman|subjects=%1|seed=1").arg(makeHumanSubjects).toUtf8());
    const QFileInfo dir(source.path);
    hash.addData(dir.canonicalFilePath().toUtf8());
    QDirIterator it(dir.canonicalFilePath(), QDir::Files, QDirIterator::Subdirectories);
    QStringList entries;
    while (it.hasNext()) {
      const QFileInfo f(it.next());
      entries << QString("%1|%2|%3")
                     .arg(f.filePath())
                     .arg(f.size())
                     .arg(f.lastModified().toMSecsSinceEpoch());
    }
    entries.sort();
    hash.addData(entries.join('\n').toUtf8());
  } else {
    // The set's content, byte for byte: the manifest and every file it names. Sizes and
    // times would miss a subject changed in place with its time restored; reading the files
    // costs little next to training on them.
    const TrainingSetManifest manifest = readTrainingSetManifest(source.path.toStdString());
    addFile(hash, manifest.manifestFile);
    addFile(hash, manifest.templateFile);
    addFile(hash, manifest.measurementsFile);
    for (const TrainingSetManifest::Subject& subject : manifest.subjects)
      addFile(hash, subject.mesh);
  }
  const QString prefix = source.kind == ModelSource::Kind::MakeHuman ? QString("makehuman-")
                                                                     : QString("set-");
  return QDir(cacheDir).filePath(prefix + hash.result().toHex().left(16) + modelFileExtension);
}

void ModelLoader::load(const ModelSource& source) {
  cancel();
  if (thread_.joinable()) thread_.join();
  cancel_.emplace();
  busy_ = true;
  thread_ = std::thread(&ModelLoader::run, this, source, cacheDir_, cancel_->token(), generation_);
}

void ModelLoader::run(ModelSource source, QString cacheDir, CancellationToken cancel,
                      unsigned generation) {
  const auto report = [&](const QString& step, int done, int total) {
    post(generation, false, [this, step, done, total] { emit progress(step, done, total); });
  };
  try {
    if (source.kind == ModelSource::Kind::TrainingSet)
      report(tr("Checking the training set"), 0, 1);
    const QString cache = cacheFileIn(cacheDir, source); // reads the set's files: off the GUI thread
    std::shared_ptr<const Model> model;
    bool fromCache = false;
    const std::string sourceText = source.describe().toStdString();

    if (source.kind == ModelSource::Kind::ModelFile) {
      report(tr("Reading the model"), 0, 1);
      model = std::make_shared<const Model>(readModel(source.path.toStdString()));
    } else if (!cache.isEmpty() && QFileInfo::exists(cache)) {
      report(tr("Reading the cached model"), 0, 1);
      try {
        model = std::make_shared<const Model>(readModel(cache.toStdString()));
        fromCache = true;
      } catch (const std::exception& e) {
        // A damaged cache is not the user's problem: train again and replace it.
        qWarning("ignoring the cached model %s: %s", qPrintable(cache), e.what());
      }
    }
    if (!model) {
      TrainingSet set;
      const QString subjectsStep = source.kind == ModelSource::Kind::BuiltIn
                                       ? tr("Generating the built-in bodies")
                                       : tr("Loading the training bodies");
      const LoadProgress subjects = [&](int done, int total) {
        report(subjectsStep, done, total);
      };
      if (source.kind == ModelSource::Kind::BuiltIn) {
        report(tr("Meshing the body template"), 0, 0); // before the first body
        set = builtInPopulation(source.sex, subjects, cancel);
      } else if (source.kind == ModelSource::Kind::MakeHuman) {
        makehuman::MakeHumanImportOptions options;
        options.dataDir = source.path.toStdString();
        options.subjects = makeHumanSubjects;
        options.progress = [&](int done, int total) {
          report(tr("Importing MakeHuman bodies"), done, total);
        };
        options.cancel = cancel;
        set = makehuman::importMakeHuman(options);
      } else {
        TrainingSetLoadOptions options;
        options.progress = subjects;
        options.cancel = cancel;
        set = loadTrainingSet(source.path.toStdString(), options);
        requirePlausibleBodySizes(source.path.toStdString(), set); // metres declared as mm
      }
      cancel.throwIfCancelled();
      const TrainingProgress training = [&](const std::string& step, int done, int total) {
        report(tr("Training: %1").arg(QString::fromStdString(step)), done, total);
      };
      model = std::make_shared<const Model>(trainModel(set, {}, training, cancel));
      if (!cache.isEmpty()) {
        try {
          QDir().mkpath(QFileInfo(cache).absolutePath());
          writeModel(cache.toStdString(), *model);
          if (source.kind == ModelSource::Kind::BuiltIn) removeStaleBuiltInCaches(cache);
        } catch (const std::exception& e) {
          qWarning("could not cache the model: %s", e.what());
        }
      }
    }
    cancel.throwIfCancelled();
    report(tr("Preparing the predictor"), 0, 1);
    auto ready = std::make_shared<const LoadedModel>(prepareModel(model, source.describe()));
    cancel.throwIfCancelled();
    post(generation, true, [this, ready, fromCache] { emit loaded(ready, fromCache); });
  } catch (const Cancelled&) {
    // cancel() has ended the load already.
  } catch (const std::exception& e) {
    post(generation, true, [this, message = QString::fromStdString(e.what())] {
      emit failed(message);
    });
  }
}

} // namespace mensura::ui
