#include "ui/LatencyProbe.h"

#include "core/common/SampleQuantile.h"
#include "ui/BodyView.h"
#include "ui/DesignSession.h"
#include "ui/MeasurementPanel.h"
#include "ui/Viewport.h"

#include <QRandomGenerator>
#include <QSlider>

#include <algorithm>

namespace mensura::ui {

namespace {
double median(std::vector<double> v) { return sampleMedian(std::move(v), -1.0); } // -1: none
double maximum(const std::vector<double>& v) {
  return v.empty() ? -1 : *std::max_element(v.begin(), v.end());
}
constexpr int burstMoves = 5, burstGapMs = 40;
} // namespace

LatencyProbe::LatencyProbe(DesignSession& session, const BodyView& body, Viewport& viewport,
                           MeasurementPanel& panel, int steps, QObject* parent)
    : QObject(parent), session_(session), body_(body), panel_(panel),
      firstFrameFrom_(body.shownJob()), steps_(steps) {
  connect(&viewport, &Viewport::frameDrawn, this, &LatencyProbe::onFrameDrawn);
  connect(&session_, &DesignSession::resultChanged, this, [this] { finalPending_ = true; });
  poll_.setInterval(5);
  connect(&poll_, &QTimer::timeout, this, &LatencyProbe::stepFinished);
  ticker_.setInterval(10);
  ticker_.setTimerType(Qt::PreciseTimer);
  connect(&ticker_, &QTimer::timeout, this, [this] {
    const qint64 now = tickClock_.elapsed();
    // Only while a prediction runs: that is when the GUI could stall.
    if (lastTick_ >= 0 && !session_.isFinal())
      tickLateness_.push_back(double(now - lastTick_ - ticker_.interval()));
    lastTick_ = now;
  });
}

void LatencyProbe::start() {
  tickClock_.start();
  ticker_.start();
  step();
}

void LatencyProbe::onFrameDrawn() {
  const qint64 now = session_.now();
  for (quint64 r = firstFrameFrom_ + 1; r <= body_.shownJob(); ++r)
    if (const qint64 t = session_.requestTime(r); t >= 0) log_.firstFrame.push_back(double(now - t));
  firstFrameFrom_ = std::max(firstFrameFrom_, body_.shownJob());
  if (finalPending_ && session_.result()) {
    finalPending_ = false;
    if (const qint64 t = session_.requestTime(session_.result()->id); t >= 0)
      log_.finalFrame.push_back(double(now - t));
    const PredictionResult& r = session_.result()->result;
    log_.prediction.push_back(r.featureAnalysis.milliseconds + r.stage1.milliseconds +
                              r.stage2.milliseconds);
  }
}

void LatencyProbe::step() {
  DesignSession& session = session_;
  // Sliders of every group but breadths, in turn.
  std::vector<int> rows;
  for (int i = 0; i < session.count(); ++i)
    if (session.definition(i).group != MeasurementGroup::Breadths) rows.push_back(i);
  QSlider* slider = panel_.row(rows[std::size_t(step_) % rows.size()])->slider();
  burst_ = step_ % 2 == 1;
  finalsBefore_ = log_.finalFrame.size();
  firstFromRest_ = log_.firstFrame.size();
  QRandomGenerator* rng = &random_;
  const int moves = burst_ ? burstMoves : 1;
  for (int k = 0; k < moves; ++k) {
    QTimer::singleShot(k * burstGapMs, this, [this, slider, rng, k, moves] {
      slider->setValue(sliderSteps / 4 + int(rng->bounded(sliderSteps / 2)));
      if (k == moves - 1) {
        awaited_ = session_.latestRequest();
        poll_.start();
      }
    });
  }
}

void LatencyProbe::stepFinished() {
  const DesignSession& session = session_;
  const LatencyLog& log = log_;
  // Done when the awaited request's final body has been drawn.
  if (!session.result() || session.result()->id != awaited_ || log.finalFrame.size() <= finalsBefore_)
    return;
  poll_.stop();
  std::vector<double>& first = burst_ ? burstFirst_ : restFirst_;
  first.insert(first.end(), log.firstFrame.begin() + long(firstFromRest_), log.firstFrame.end());
  (burst_ ? burstFinal_ : restFinal_).push_back(log.finalFrame.back());
  if (++step_ < steps_) {
    QTimer::singleShot(100, this, &LatencyProbe::step);
    return;
  }
  ticker_.stop();
  const PredictionWorker::Counters c = session_.worker().counters();
  const QString json =
      QString("{\"steps\": %1, \"vertices\": %2, \"measurements\": %3,\n"
              " \"fromRest\": {\"moves\": %4, \"firstFrameMedianMs\": %5, \"finalFrameMedianMs\": %6, "
              "\"finalFrameMaxMs\": %7},\n"
              " \"whilePredicting\": {\"moves\": %8, \"firstFrameMedianMs\": %9, \"firstFrameMaxMs\": %10, "
              "\"finalFrameMedianMs\": %11},\n"
              " \"guiTimerLatenessMedianMs\": %12, \"guiTimerLatenessMaxMs\": %13,\n"
              " \"predictions\": {\"requested\": %14, \"started\": %15, \"completed\": %16, \"cancelled\": %17, "
              "\"computeMedianMs\": %18}}")
          .arg(steps_)
          .arg(session.model().vertexCount())
          .arg(session.count())
          .arg(restFirst_.size())
          .arg(median(restFirst_), 0, 'f', 1)
          .arg(median(restFinal_), 0, 'f', 1)
          .arg(maximum(restFinal_), 0, 'f', 1)
          .arg(burstFirst_.size())
          .arg(median(burstFirst_), 0, 'f', 1)
          .arg(maximum(burstFirst_), 0, 'f', 1)
          .arg(median(burstFinal_), 0, 'f', 1)
          .arg(median(tickLateness_), 0, 'f', 1)
          .arg(maximum(tickLateness_), 0, 'f', 1)
          .arg(c.requested)
          .arg(c.started)
          .arg(c.completed)
          .arg(c.cancelled)
          .arg(median(log.prediction), 0, 'f', 1);
  emit done(json);
}

} // namespace mensura::ui
