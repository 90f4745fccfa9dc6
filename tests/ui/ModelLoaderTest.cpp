// The model cache's housekeeping (ui/ModelLoader): writing a new built-in model removes the
// built-in models of other versions beside it, and nothing else.
#include "ui/ModelLoader.h"

#include "core/io/ModelFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura;
using namespace mensura::ui;

class ModelLoaderTest : public QObject {
  Q_OBJECT
private slots:
  void removesOnlyTheOtherBuiltInModels() {
    QTemporaryDir dir;
    const QString ext = modelFileExtension;
    const QStringList names{"builtin-old1" + ext, "builtin-new" + ext, "builtin-old2" + ext,
                            "set-mine" + ext, "builtin-notes.txt"};
    for (const QString& name : names) {
      QFile f(dir.filePath(name));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("x");
    }
    ModelLoader::removeStaleBuiltInCaches(dir.filePath("builtin-new" + ext));
    QStringList left = QDir(dir.path()).entryList(QDir::Files);
    left.sort();
    QCOMPARE(left, (QStringList{"builtin-new" + ext, "builtin-notes.txt", "set-mine" + ext}));
  }
};

QTEST_APPLESS_MAIN(ModelLoaderTest)
#include "ModelLoaderTest.moc"
