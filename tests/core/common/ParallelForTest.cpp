#include "core/common/ParallelFor.h"

#include <QtTest>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

using mensura::parallelFor;

class ParallelForTest : public QObject {
  Q_OBJECT
private slots:
  void everyIndexRunsOnce() {
    for (const int threads : {0, 1, 3, 64}) {
      std::vector<std::atomic<int>> runs(1000);
      parallelFor(1000, threads, [&](int i) { ++runs[std::size_t(i)]; });
      for (const auto& r : runs) QCOMPARE(r.load(), 1);
    }
  }
  void nothingToDo() {
    int calls = 0;
    parallelFor(0, 4, [&](int) { ++calls; });
    QCOMPARE(calls, 0);
  }
  // The error of the lowest failing index, whichever thread met its failure first.
  void lowestFailureIsRethrownAfterAllRan() {
    std::atomic<int> ran{0};
    QString message;
    try {
      parallelFor(200, 4, [&](int i) {
        ++ran;
        if (i == 150 || i == 17 || i == 90) throw std::runtime_error("task " + std::to_string(i));
      });
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    QCOMPARE(message, QString("task 17"));
    QCOMPARE(ran.load(), 200);
  }
};

QTEST_APPLESS_MAIN(ParallelForTest)
#include "ParallelForTest.moc"
