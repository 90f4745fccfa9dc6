// File names from ids (core/io/UniqueFileNames): safe characters only, never hidden or a path,
// never two alike, even where the file system ignores letter case.
#include "core/io/UniqueFileNames.h"

#include <QtTest>

using namespace mensura;

class UniqueFileNamesTest : public QObject {
  Q_OBJECT
private slots:
  void namesAreSafe() {
    UniqueFileNames names;
    QCOMPARE(names.add("subject-01_a.b"), std::string("subject-01_a.b"));
    QCOMPARE(names.add("../../etc/passwd"), std::string("_.._.._etc_passwd"));
    QCOMPARE(names.add(".hidden"), std::string("_.hidden"));
    QCOMPARE(names.add(""), std::string("_"));
    QCOMPARE(names.add("."), std::string("_."));
    QCOMPARE(names.add(".."), std::string("_.."));
    QCOMPARE(names.add("line\nbreak"), std::string("line_break"));
    QCOMPARE(names.add(std::string(300, 'x')).size(), std::size_t{100});
  }
  void namesNeverRepeat() {
    UniqueFileNames names;
    bool suffixed = true;
    QCOMPARE(names.add("a/b", &suffixed), std::string("a_b"));
    QVERIFY(!suffixed);
    QCOMPARE(names.add("a_b", &suffixed), std::string("a_b-2"));
    QVERIFY(suffixed);
    QCOMPARE(names.add("A_B"), std::string("A_B-3")); // a_b and A_B are one file on some disks
    QCOMPARE(names.add("a_b-2"), std::string("a_b-2-2"));
    QCOMPARE(names.add("a:b"), std::string("a_b-4"));
  }
};

QTEST_APPLESS_MAIN(UniqueFileNamesTest)
#include "UniqueFileNamesTest.moc"
