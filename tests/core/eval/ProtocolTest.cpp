// The evaluation's vocabulary: protocol and method lists parsed in order, shell radii as
// numbers, names that read back, and every bad list refused with the item named.
#include "core/eval/Protocol.h"

#include <QtTest>

#include <stdexcept>

using namespace mensura::eval;

namespace {
// The message of the std::invalid_argument `parse` throws, or "" when it throws none.
template <typename Parse> std::string refusal(Parse parse) {
  try {
    parse();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
} // namespace

class ProtocolTest : public QObject {
  Q_OBJECT
private slots:
  void protocolsInOrder() {
    const std::vector<Protocol> p = parseProtocols("close, 2,4 ,2.5,real,meas");
    QCOMPARE(p.size(), std::size_t(6));
    QVERIFY(p[0].kind == Protocol::Kind::Close && p[0].isSynthetic() && !p[0].hasTruthMesh());
    QVERIFY(p[1].kind == Protocol::Kind::Shell && p[1].k == 2.0);
    QCOMPARE(p[3].k, 2.5);
    QVERIFY(p[4].hasTruthMesh() && !p[4].isSynthetic());
    QVERIFY(p[5].kind == Protocol::Kind::Meas && !p[5].isSynthetic());
    QStringList names;
    for (const Protocol& q : p) names << QString::fromStdString(q.name());
    QCOMPARE(names.join(','), QString("close,2,4,2.5,real,meas"));
  }

  void methodsInOrder() {
    const std::vector<Method> m = parseMethods("full,sgplvm,fa,pca");
    QCOMPARE(m, (std::vector<Method>{Method::Full, Method::Sgplvm, Method::FeatureAnalysis,
                                     Method::Pca}));
    QStringList names;
    for (const Method x : m) names << toString(x);
    QCOMPARE(names.join(','), QString("full,sgplvm,fa,pca"));
  }

  void badListsNameTheItem() {
    QCOMPARE(refusal([] { parseProtocols("close,close"); }), std::string("protocol 'close' is listed twice"));
    QCOMPARE(refusal([] { parseProtocols("close,,real"); }), std::string("empty item in the protocol list"));
    QCOMPARE(refusal([] { parseProtocols(""); }), std::string("no protocol given"));
    for (const char* bad : {"0", "-2", "101", "2x", "nan", "inf", "shell"})
      QVERIFY2(refusal([&] { parseProtocols(bad); }).find(std::string("protocol '") + bad + "'") == 0,
               bad);
    QVERIFY(refusal([] { parseMethods("fa,gplvm"); }).find("method 'gplvm' is not sgplvm, ") == 0);
    QCOMPARE(refusal([] { parseMethods("pca,pca"); }), std::string("method 'pca' is listed twice"));
  }
};

QTEST_APPLESS_MAIN(ProtocolTest)
#include "ProtocolTest.moc"
