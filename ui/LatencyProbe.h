#pragma once
// `mensura --measure-latency N`: moves sliders through the real widgets and reports how long a
// designer waits, as medians over N steps (JSON on stdout):
//   - from a slider move to the first frame that shows a newer body (the feature-analysis shape
//     at the latest), and to the frame that shows its final body;
//   - the same for moves made while the previous prediction is still running (bursts of moves
//     40 ms apart, as in a drag), whose first frames show how quickly a running job gives way;
//   - how late a 10 ms timer fires on the GUI thread while predictions run (the GUI's own
//     responsiveness: anything near a frame time means it never froze).

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <vector>

namespace mensura::ui {

class MainWindow;

class LatencyProbe : public QObject {
  Q_OBJECT
public:
  LatencyProbe(MainWindow& window, int steps);
  void start();

signals:
  void done(QString json);

private:
  void step();
  void stepFinished();

  MainWindow& window_;
  int steps_, step_ = 0;
  std::size_t firstFromRest_ = 0, finalsBefore_ = 0;
  std::vector<double> restFirst_, restFinal_, burstFirst_, burstFinal_;
  QTimer poll_, ticker_;
  QElapsedTimer tickClock_;
  qint64 lastTick_ = -1;
  std::vector<double> tickLateness_;
  quint64 awaited_ = 0; // the request whose final frame ends the step
  bool burst_ = false;
};

} // namespace mensura::ui
