// The split of a set into training and held-out subjects, and the protocol and method lists.
#include "core/eval/Protocol.h"
#include "core/eval/SubjectSplit.h"

#include <QtTest>

#include <algorithm>
#include <set>

using namespace mensura::eval;

class SubjectSplitTest : public QObject {
  Q_OBJECT
private slots:
  void splitIsDisjointSeededAndComplete() {
    const SubjectSplit a = splitSubjects(200, 0, 50, 1);
    QCOMPARE(a.training.size(), std::size_t(150));
    QCOMPARE(a.holdout.size(), std::size_t(50));
    QVERIFY(std::is_sorted(a.training.begin(), a.training.end()));
    std::set<int> all(a.training.begin(), a.training.end());
    all.insert(a.holdout.begin(), a.holdout.end());
    QCOMPARE(all.size(), std::size_t(200)); // disjoint and covering every subject
    QCOMPARE(*all.begin(), 0);
    QCOMPARE(*all.rbegin(), 199);
    const SubjectSplit same = splitSubjects(200, 0, 50, 1), other = splitSubjects(200, 0, 50, 2);
    QCOMPARE(same.holdout, a.holdout);
    QVERIFY(other.holdout != a.holdout);
    const SubjectSplit fewer = splitSubjects(200, 40, 10, 1);
    QCOMPARE(fewer.training.size(), std::size_t(40));
    QCOMPARE(fewer.holdout.size(), std::size_t(10));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, splitSubjects(10, 8, 5, 1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, splitSubjects(10, 0, 8, 1)); // 2 would train
  }

  void protocolsAndMethodsParse() {
    const std::vector<Protocol> p = parseProtocols("close,2,4.5,real,meas");
    QCOMPARE(p.size(), std::size_t(5));
    QCOMPARE(p[0].name(), std::string("close"));
    QVERIFY(p[1].kind == Protocol::Kind::Shell && p[1].k == 2.0);
    QCOMPARE(p[2].name(), std::string("4.5"));
    QVERIFY(p[3].hasTruthMesh() && !p[4].hasTruthMesh());
    QVERIFY(p[0].isSynthetic() && p[1].isSynthetic() && !p[4].isSynthetic());
    for (const char* bad : {"", "close,close", "far", "-2", "0", "2,2"})
      QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseProtocols(bad));
    const std::vector<Method> m = parseMethods("full,fa");
    QVERIFY(m.size() == 2 && m[0] == Method::Full && m[1] == Method::FeatureAnalysis);
    QCOMPARE(std::string(toString(Method::Sgplvm)), std::string("sgplvm"));
    for (const char* bad : {"", "fa,fa", "ours"})
      QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseMethods(bad));
  }
};

QTEST_APPLESS_MAIN(SubjectSplitTest)
#include "SubjectSplitTest.moc"
