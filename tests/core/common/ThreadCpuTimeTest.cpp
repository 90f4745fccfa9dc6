// threadCpuMilliseconds: the calling thread's CPU time. It can never run ahead of the wall
// clock, it grows while the thread computes, and a sleeping thread, or another thread's work,
// adds almost nothing to it.
#include "core/common/ThreadCpuTime.h"

#include <QtTest>

#include <chrono>
#include <thread>

using namespace mensura;
using Clock = std::chrono::steady_clock;

namespace {
double wallMsSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// Spins until this thread has used `ms` of CPU time.
void burn(double ms) {
  const double start = threadCpuMilliseconds();
  volatile double sink = 0;
  while (threadCpuMilliseconds() - start < ms)
    for (int i = 0; i < 10000; ++i) sink = sink + i;
}
} // namespace

class ThreadCpuTimeTest : public QObject {
  Q_OBJECT
private slots:
  void growsWithWorkAndNeverPassesTheWallClock() {
    const double cpu = threadCpuMilliseconds();
    QVERIFY(cpu >= 0.0);
    const Clock::time_point wall = Clock::now();
    burn(30.0);
    const double used = threadCpuMilliseconds() - cpu;
    QVERIFY(used >= 30.0);
    QVERIFY2(used <= wallMsSince(wall) + 1.0, qPrintable(QString::number(used)));
  }

  void sleepAndOtherThreadsDoNotCount() {
    const double before = threadCpuMilliseconds();
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    std::thread other([] { burn(60.0); });
    other.join();
    QVERIFY2(threadCpuMilliseconds() - before < 20.0,
             qPrintable(QString::number(threadCpuMilliseconds() - before)));
  }
};

QTEST_APPLESS_MAIN(ThreadCpuTimeTest)
#include "ThreadCpuTimeTest.moc"
