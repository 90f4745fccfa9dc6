#pragma once
// Predictions off the GUI thread. One background thread runs one job at a time; request()
// never waits for it (it computes feature analysis alone, about a millisecond). While a slider
// is dragged requests coalesce: a request replaces the one waiting (the latest value wins) and
// cancels the running job through its CancellationSource, so the thread always moves on to the
// newest targets. Shapes are reported as the stages produce them (feature analysis at once,
// computed by request() itself, then stage 1's and stage 2's intermediate shapes at most every
// `shapeInterval` and stage 1's last), then the result, which carries the final shape and its
// linearisations.
// A failure is reported as a message; nothing thrown in the thread escapes it.

#include "core/common/Cancellation.h"
#include "core/fit/Predictor.h"

#include <QObject>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace mensura::ui {

// What a finished job hands back.
struct PredictionOutput {
  quint64 id = 0;
  PredictionResult result;
};

class PredictionWorker : public QObject {
  Q_OBJECT
public:
  explicit PredictionWorker(QObject* parent = nullptr);
  ~PredictionWorker() override; // cancels the running job and joins the thread

  // The model used from the next job on (a running job is cancelled). May be null.
  void setModel(std::shared_ptr<const Predictor> predictor);

  // Queues a prediction and returns its id (increasing). Replaces a queued one, cancels the
  // running one.
  quint64 request(const Targets& targets, const PredictionParameters& parameters);
  // Cancels the running and the queued job.
  void cancelAll();

  // The worker thread's nice value (Linux), above the GUI's 0.
  static constexpr int workerNice = 4;

  struct Counters {
    int requested = 0, started = 0, completed = 0, cancelled = 0, failed = 0;
  };
  Counters counters() const;
  bool idle() const; // nothing running, nothing queued

signals:
  // A shape of job `id`; final == true for the last report of a stage.
  void shapeReady(quint64 id, mensura::Stage stage, bool stageFinished,
                  std::shared_ptr<const mensura::Vertices> vertices);
  void finished(std::shared_ptr<const mensura::ui::PredictionOutput> output);
  void failed(quint64 id, QString message);
  void cancelled(quint64 id);

private:
  struct Job {
    quint64 id = 0;
    Targets targets;
    PredictionParameters parameters;
    std::shared_ptr<const Predictor> predictor;
    bool featureAnalysisReported = false; // by request(), on the caller's thread
  };
  // Feature analysis takes about a millisecond: request() computes it on the caller's thread,
  // so that the body follows a slider without waiting for the thread's turn. Returns whether
  // it was reported.
  bool reportFeatureAnalysis(quint64 id, const Predictor* predictor, const Targets& targets,
                             const PredictionParameters& parameters);
  void run();
  void execute(const Job& job, const CancellationToken& token);

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> queued_;
  std::optional<CancellationSource> running_; // of the job in progress
  bool stop_ = false;
  quint64 nextId_ = 1;
  std::shared_ptr<const Predictor> predictor_;
  Counters counters_;
  // Minimum time between two intermediate shapes (stage ends are always reported).
  static constexpr std::chrono::milliseconds shapeInterval{100};
  std::thread thread_;
};

} // namespace mensura::ui

Q_DECLARE_METATYPE(mensura::Stage)
Q_DECLARE_METATYPE(std::shared_ptr<const mensura::Vertices>)
Q_DECLARE_METATYPE(std::shared_ptr<const mensura::ui::PredictionOutput>)
