// What a path given to the designer is: a set folder (or its manifest), a model, a design, a
// reference mesh, or nothing it opens.
#include "ui/OpenTarget.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace mensura::ui;

class OpenTargetTest : public QObject {
  Q_OBJECT
private slots:
  void tellsTheKindsApart() {
    QTemporaryDir dir;
    QDir(dir.path()).mkdir("set");
    QDir(dir.path()).mkdir("empty");
    QFile manifest(dir.filePath("set/manifest.json"));
    QVERIFY(manifest.open(QIODevice::WriteOnly));
    manifest.close();
    const struct {
      QString path;
      OpenKind kind;
      QString resolved;
    } cases[] = {
        {dir.filePath("set"), OpenKind::TrainingSet, dir.filePath("set")},
        {dir.filePath("set/manifest.json"), OpenKind::TrainingSet, dir.filePath("set")},
        {dir.filePath("empty"), OpenKind::Unknown, dir.filePath("empty")},
        {"/x/body.mensura-model", OpenKind::Model, "/x/body.mensura-model"},
        {"/x/BODY.MENSURA-MODEL", OpenKind::Model, "/x/BODY.MENSURA-MODEL"},
        {"/x/tall.mensura-design.json", OpenKind::Design, "/x/tall.mensura-design.json"},
        {"/x/old-design.json", OpenKind::Design, "/x/old-design.json"},
        {"/x/scan.PLY", OpenKind::ReferenceMesh, "/x/scan.PLY"},
        {"/x/scan.stl", OpenKind::ReferenceMesh, "/x/scan.stl"},
        {"/x/body.glb", OpenKind::Unknown, "/x/body.glb"}, // written, not read
        {"/x/notes.txt", OpenKind::Unknown, "/x/notes.txt"},
    };
    for (const auto& c : cases) {
      const OpenTarget t = classifyOpenTarget(c.path);
      QVERIFY2(t.kind == c.kind, qPrintable(c.path));
      QCOMPARE(t.path, c.resolved);
    }
    QCOMPARE(describe(OpenKind::Model), QString("a model"));
  }
};

QTEST_APPLESS_MAIN(OpenTargetTest)
#include "OpenTargetTest.moc"
