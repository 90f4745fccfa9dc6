#include "core/common/ParallelFor.h"

#include <QtTest>

#include <atomic>
#include <mutex>
#include <thread>
#include <stdexcept>
#include <string>
#include <vector>

using namespace mensura;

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

  // Progress comes on the calling thread, never concurrently, ends at count and never goes back.
  void progressIsToldOnTheCallingThread() {
    for (const int threads : {1, 4}) {
      std::vector<int> told;
      bool elsewhere = false;
      const auto caller = std::this_thread::get_id();
      ParallelOptions options;
      options.threads = threads;
      options.progress = [&](int done, int count) {
        elsewhere |= std::this_thread::get_id() != caller || count != 300;
        told.push_back(done);
      };
      parallelFor(300, [](int) { std::this_thread::sleep_for(std::chrono::microseconds(50)); },
                  options);
      QVERIFY(!elsewhere);
      QVERIFY(!told.empty());
      QCOMPARE(told.back(), 300);
      QVERIFY(std::is_sorted(told.begin(), told.end()));
    }
    std::vector<int> empty;
    ParallelOptions options;
    options.progress = [&](int done, int count) { empty = {done, count}; };
    parallelFor(0, [](int) {}, options);
    QCOMPARE(empty, (std::vector<int>{0, 0}));
  }

  // Loading a set stops at its first bad subject; one worker makes "after" exact.
  void skipsWhatComesAfterAFailure() {
    std::atomic<int> ran{0};
    ParallelOptions options;
    options.threads = 1;
    options.skipAfterFailure = true;
    const auto work = [&](int i) {
      ++ran;
      if (i == 10) throw std::runtime_error("bad");
    };
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, parallelFor(100, work, options));
    QCOMPARE(ran.load(), 11);
  }

  void aCancelledRunStartsNoMoreAndSaysCancelled() {
    CancellationSource source;
    std::atomic<int> ran{0};
    ParallelOptions options;
    options.threads = 1;
    options.cancel = source.token();
    const auto work = [&](int i) {
      ++ran;
      if (i == 5) source.cancel();
    };
    QVERIFY_THROWS_EXCEPTION(Cancelled, parallelFor(100, work, options));
    QCOMPARE(ran.load(), 6);
  }

  // A progress callback that throws (a full terminal, a closed pipe) stops the run.
  void aFailingProgressStopsTheRun() {
    std::atomic<int> ran{0};
    ParallelOptions options;
    options.threads = 2;
    options.progress = [](int, int) { throw std::logic_error("progress"); };
    const auto work = [&](int) {
      ++ran;
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    };
    QVERIFY_THROWS_EXCEPTION(std::logic_error, parallelFor(10000, work, options));
    QVERIFY(ran.load() < 10000);
  }
};

QTEST_APPLESS_MAIN(ParallelForTest)
#include "ParallelForTest.moc"
