#include "core/common/Cancellation.h"

#include <QtTest>
#include <thread>

using namespace mensura;

class CancellationTest : public QObject {
  Q_OBJECT
private slots:
  void defaultTokenNeverCancels() {
    const CancellationToken token;
    QVERIFY(!token.isCancelled());
    token.throwIfCancelled(); // must not throw
  }
  void cancelIsSeenByTokensOnOtherThreads() {
    CancellationSource source;
    const CancellationToken token = source.token();
    QVERIFY(!token.isCancelled());
    std::thread([&] { source.cancel(); }).join();
    QVERIFY(token.isCancelled());
    QVERIFY_THROWS_EXCEPTION(Cancelled, token.throwIfCancelled());
  }
  void sourcesAreIndependent() {
    CancellationSource a, b;
    a.cancel();
    QVERIFY(a.token().isCancelled());
    QVERIFY(!b.token().isCancelled());
  }
};

QTEST_APPLESS_MAIN(CancellationTest)
#include "CancellationTest.moc"
