#include "ui/PredictionWorker.h"

#include <exception>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace mensura::ui {

PredictionWorker::PredictionWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<mensura::Stage>();
  qRegisterMetaType<std::shared_ptr<const mensura::Vertices>>();
  qRegisterMetaType<std::shared_ptr<const mensura::ui::PredictionOutput>>();
  thread_ = std::thread([this] { run(); });
}

PredictionWorker::~PredictionWorker() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
    queued_.reset();
    if (running_) running_->cancel();
  }
  wake_.notify_all();
  thread_.join();
}

void PredictionWorker::setModel(std::shared_ptr<const Predictor> predictor) {
  const std::lock_guard lock(mutex_);
  predictor_ = std::move(predictor);
  queued_.reset();
  if (running_) running_->cancel();
}

quint64 PredictionWorker::request(const Targets& targets, const PredictionParameters& parameters) {
  quint64 id;
  std::shared_ptr<const Predictor> predictor;
  {
    const std::lock_guard lock(mutex_);
    id = nextId_++;
    ++counters_.requested;
    predictor = predictor_;
  }
  // Before the job is queued: its shape reaches the receivers before any of the thread's.
  const bool reported = reportFeatureAnalysis(id, predictor.get(), targets, parameters);
  {
    const std::lock_guard lock(mutex_);
    queued_ = Job{id, targets, parameters, std::move(predictor), reported};
    if (running_) running_->cancel();
  }
  wake_.notify_all();
  return id;
}

bool PredictionWorker::reportFeatureAnalysis(quint64 id, const Predictor* predictor,
                                             const Targets& targets,
                                             const PredictionParameters& parameters) {
  if (!predictor) return false;
  std::shared_ptr<const Vertices> shape;
  try {
    shape = std::make_shared<const Vertices>(predictor->featureAnalysis(targets, parameters));
  } catch (const std::exception&) {
    return false; // the job reports the failure
  }
  // Queued, as the thread's reports are: it reaches the receivers once the caller has returned,
  // and before the window repaints the widgets that the request changed.
  QMetaObject::invokeMethod(
      this, [this, id, shape] { emit shapeReady(id, Stage::FeatureAnalysis, true, shape); },
      Qt::QueuedConnection);
  return true;
}

void PredictionWorker::cancelAll() {
  const std::lock_guard lock(mutex_);
  queued_.reset();
  if (running_) running_->cancel();
}

PredictionWorker::Counters PredictionWorker::counters() const {
  const std::lock_guard lock(mutex_);
  return counters_;
}

bool PredictionWorker::idle() const {
  const std::lock_guard lock(mutex_);
  return !queued_ && !running_;
}

void PredictionWorker::run() {
#ifdef __linux__
  // Below the GUI thread (Linux nices threads one by one): on a busy machine the frame that
  // shows the body, drawn by the GUI thread and Mesa's threads, comes before the refinement.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), workerNice);
#endif
  for (;;) {
    Job job;
    CancellationToken token;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || queued_; });
      if (stop_) return;
      job = std::move(*queued_);
      queued_.reset();
      running_.emplace();
      token = running_->token();
      ++counters_.started;
    }
    execute(job, token);
    const std::lock_guard lock(mutex_);
    running_.reset();
  }
}

void PredictionWorker::execute(const Job& job, const CancellationToken& token) {
  const auto count = [this](int Counters::*field) {
    const std::lock_guard lock(mutex_);
    ++(counters_.*field);
  };
  try {
    if (!job.predictor) throw std::runtime_error("no model is loaded");
    using Clock = std::chrono::steady_clock;
    Clock::time_point lastShape{};
    const Vertices* lastSent = nullptr;
    const ProgressCallback progress = [&](const Progress& p) {
      token.throwIfCancelled();
      if (!p.vertices || p.vertices.get() == lastSent) return;
      if (job.featureAnalysisReported && p.stage == Stage::FeatureAnalysis) return;
      // The result follows at once with this shape: a draft frame of it would only delay the
      // final one.
      if (p.stage == Stage::Stage2 && p.stageFinished) return;
      const Clock::time_point now = Clock::now();
      if (!p.stageFinished && now - lastShape < shapeInterval) return;
      lastShape = now;
      lastSent = p.vertices.get();
      emit shapeReady(job.id, p.stage, p.stageFinished, p.vertices);
    };
    auto output = std::make_shared<PredictionOutput>();
    output->id = job.id;
    output->result = job.predictor->predict(job.targets, job.parameters, progress, token);
    count(&Counters::completed);
    emit finished(std::move(output));
  } catch (const Cancelled&) {
    count(&Counters::cancelled);
    emit cancelled(job.id);
  } catch (const std::exception& e) {
    count(&Counters::failed);
    emit failed(job.id, QString::fromStdString(e.what()));
  } catch (...) {
    count(&Counters::failed);
    emit failed(job.id, QStringLiteral("unknown error in the prediction"));
  }
}

} // namespace mensura::ui
