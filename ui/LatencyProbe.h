#pragma once
// `mensura --measure-latency N`: moves sliders through the real widgets and reports how long a
// designer waits, as medians over N steps (JSON on stdout):
//   - from a slider move to the first frame that shows a newer body (the feature-analysis shape
//     at the latest), and to the frame that shows its final body;
//   - the same for moves made while the previous prediction is still running (bursts of moves
//     40 ms apart, as in a drag), whose first frames show how quickly a running job gives way;
//   - how late a 10 ms timer fires on the GUI thread while predictions run (the GUI's own
//     responsiveness: anything near a frame time means it never froze);
//   - how long the worker took for the final bodies shown (so the final frame's wait splits
//     into prediction and the rest).
// The moves are seeded, so that runs compare.

#include <QElapsedTimer>
#include <QObject>
#include <QRandomGenerator>
#include <QTimer>

#include <vector>

namespace mensura::ui {

class BodyView;
class DesignSession;
class MeasurementPanel;
class Viewport;

// Slider-to-frame latencies in ms, one entry per request that reached the frame.
struct LatencyLog {
  std::vector<double> firstFrame; // slider move -> first frame showing a newer body
  std::vector<double> finalFrame; // slider move -> the frame showing its final body
  std::vector<double> prediction; // the worker's time for each final body shown (all stages)
};

class LatencyProbe : public QObject {
  Q_OBJECT
public:
  // Moves the panel's sliders and watches the viewport's frames and what the body view shows.
  LatencyProbe(DesignSession& session, const BodyView& body, Viewport& viewport,
               MeasurementPanel& panel, int steps, QObject* parent = nullptr);
  void start();
  const LatencyLog& log() const { return log_; }

signals:
  void done(QString json);

private:
  void step();
  void stepFinished();
  void onFrameDrawn();

  DesignSession& session_;
  const BodyView& body_;
  MeasurementPanel& panel_;
  LatencyLog log_;
  quint64 firstFrameFrom_ = 0; // requests after this have not had their first frame
  bool finalPending_ = false;  // a final result has not reached a frame yet
  int steps_, step_ = 0;
  std::size_t firstFromRest_ = 0, finalsBefore_ = 0;
  std::vector<double> restFirst_, restFinal_, burstFirst_, burstFinal_;
  QTimer poll_, ticker_;
  QElapsedTimer tickClock_;
  qint64 lastTick_ = -1;
  std::vector<double> tickLateness_;
  quint64 awaited_ = 0; // the request whose final frame ends the step
  bool burst_ = false;
  // Seeded: every run moves the same sliders to the same values, so that runs compare (how
  // many pinned values conflict decides how long stage 2 works).
  QRandomGenerator random_{20261222};
};

} // namespace mensura::ui
