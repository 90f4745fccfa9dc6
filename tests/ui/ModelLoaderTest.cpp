// The model cache (ui/ModelLoader): a training set's cache key is its files' content, so a
// subject changed in place with its size and time restored trains again; writing a new built-in
// model removes the built-in models of other versions beside it, and nothing else. A load is
// busy until its result is delivered, and a cancelled or superseded one delivers nothing.
#include "ui/ModelLoader.h"

#include "core/common/InputError.h"
#include "core/io/ModelFile.h"
#include "core/population/BuiltInPopulation.h"

#include <QDir>
#include <QSignalSpy>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>

using namespace mensura;
using namespace mensura::ui;
namespace fs = std::filesystem;

class ModelLoaderTest : public QObject {
  Q_OBJECT
  static ModelSource modelFile(const QString& path) {
    return {ModelSource::Kind::ModelFile, path};
  }

private slots:
  // The designer queues a design dropped with its set while busy(): busy() may not turn false
  // before the set's model (here: its error) reaches the GUI thread.
  void staysBusyUntilItsResultIsDelivered() {
    ModelLoader loader;
    QSignalSpy failed(&loader, &ModelLoader::failed);
    loader.load(modelFile("/no/such/model.mensura-model"));
    std::this_thread::sleep_for(std::chrono::milliseconds(300)); // the thread has ended
    QVERIFY(loader.busy());
    QCOMPARE(failed.count(), 0);
    QTRY_COMPARE(failed.count(), 1);
    QVERIFY(!loader.busy());
    QVERIFY2(failed.at(0).at(0).toString().contains("/no/such/model.mensura-model"),
             qPrintable(failed.at(0).at(0).toString()));
  }

  void aCancelledOrSupersededLoadDeliversNothing() {
    ModelLoader loader;
    QSignalSpy failed(&loader, &ModelLoader::failed);
    loader.load(modelFile("/no/such/first.mensura-model"));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    loader.load(modelFile("/no/such/second.mensura-model"));
    QTRY_COMPARE(failed.count(), 1);
    QVERIFY(failed.at(0).at(0).toString().contains("second"));

    loader.load(modelFile("/no/such/third.mensura-model"));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    loader.cancel();
    QVERIFY(!loader.busy());
    QTest::qWait(300);
    QCOMPARE(failed.count(), 1);
  }

  // The designer reads and writes the built-in model where mensura-cli does: one build for both.
  void sharesTheBuiltInModelWithTheCli() {
    ModelLoader loader;
    loader.setCacheDirectory("/some/cache");
    for (const synth::SexMix sex : {synth::SexMix::Female, synth::SexMix::Male, synth::SexMix::Mixed}) {
      ModelSource source;
      source.kind = ModelSource::Kind::BuiltIn;
      source.sex = sex;
      QCOMPARE(loader.cacheFile(source),
               QString::fromStdString(builtInModelCacheFile("/some/cache", sex).string()));
    }
  }

  void keysASetByItsContent() {
    QTemporaryDir dir;
    const fs::path set = fs::path(dir.path().toStdString()) / "set";
    fs::copy(fs::path(MENSURA_TEST_DATA_DIR) / "sets" / "cylinders", set,
             fs::copy_options::recursive);
    ModelLoader loader;
    loader.setCacheDirectory(dir.filePath("cache"));
    const ModelSource source{ModelSource::Kind::TrainingSet, QString::fromStdString(set.string())};
    const QString before = loader.cacheFile(source);
    QVERIFY(before.startsWith(dir.filePath("cache/set-")));
    QCOMPARE(loader.cacheFile(source), before);

    // One digit of one subject changed in place, its size and modification time kept.
    const fs::path subject = set / "subjects" / "c1.ply";
    struct stat info {};
    QCOMPARE(::stat(subject.c_str(), &info), 0);
    std::string text;
    {
      std::ifstream in(subject, std::ios::binary);
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::size_t digit = text.find_last_of("123456789");
    text[digit] = text[digit] == '9' ? '8' : char(text[digit] + 1);
    std::ofstream(subject, std::ios::binary | std::ios::trunc) << text;
    const timespec times[2] = {info.st_atim, info.st_mtim};
    QCOMPARE(::utimensat(AT_FDCWD, subject.c_str(), times, 0), 0);
    QCOMPARE(fs::file_size(subject), std::uintmax_t(info.st_size));
    QVERIFY(loader.cacheFile(source) != before);

    // A FIFO among the files is refused, not waited on.
    fs::remove(subject);
    QCOMPARE(::mkfifo(subject.c_str(), 0600), 0);
    QVERIFY_THROWS_EXCEPTION(InputError, loader.cacheFile(source));
  }

  // Only the same sex's built-in models of other keys go; the other sexes' models, the sets'
  // models and anything not a model stay.
  void removesOnlyTheOtherBuiltInModels() {
    QTemporaryDir dir;
    const QString ext = modelFileExtension;
    const QStringList names{"builtin-female-old1" + ext, "builtin-female-new" + ext,
                            "builtin-female-old2" + ext, "builtin-male-old1" + ext,
                            "set-mine" + ext, "builtin-female-notes.txt"};
    for (const QString& name : names) {
      QFile f(dir.filePath(name));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("x");
    }
    ModelLoader::removeStaleBuiltInCaches(dir.filePath("builtin-female-new" + ext));
    QStringList left = QDir(dir.path()).entryList(QDir::Files);
    left.sort();
    QCOMPARE(left, (QStringList{"builtin-female-new" + ext, "builtin-female-notes.txt",
                                "builtin-male-old1" + ext, "set-mine" + ext}));
  }
};

QTEST_GUILESS_MAIN(ModelLoaderTest)
#include "ModelLoaderTest.moc"
