#include "core/common/InputError.h"

#include <QtTest>

using mensura::InputError;

class InputErrorTest : public QObject {
  Q_OBJECT
private slots:
  void formatsSourceLineAndReason() {
    const InputError e("body.obj", "face 3 refers to vertex 12 of 10", 7);
    QCOMPARE(QString(e.what()), QString("body.obj:7: face 3 refers to vertex 12 of 10"));
    QCOMPARE(e.line().value(), 7L);
  }
  void omitsUnknownLine() {
    const InputError e("set/manifest.json", "missing \"template\"");
    QCOMPARE(QString(e.what()), QString("set/manifest.json: missing \"template\""));
    QVERIFY(!e.line().has_value());
  }
};

QTEST_APPLESS_MAIN(InputErrorTest)
#include "InputErrorTest.moc"
