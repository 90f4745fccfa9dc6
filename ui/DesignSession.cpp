#include "ui/DesignSession.h"

#include <QUndoCommand>

#include <algorithm>
#include <cmath>

namespace mensura::ui {

namespace {

class SetTargetCommand : public QUndoCommand {
public:
  SetTargetCommand(DesignSession& session, int index, std::optional<double> before,
                   std::optional<double> after, int mergeKey)
      : session_(session), index_(index), before_(before), after_(after), mergeKey_(mergeKey) {
    updateText();
  }
  void undo() override { session_.applyTarget(index_, before_); }
  void redo() override { session_.applyTarget(index_, after_); }
  int id() const override { return mergeKey_ ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const SetTargetCommand*>(other);
    if (!o || o->index_ != index_ || o->mergeKey_ != mergeKey_) return false;
    after_ = o->after_;
    updateText();
    return true;
  }

private:
  void updateText() {
    const QString label = QString::fromStdString(session_.definition(index_).label);
    setText(after_ ? QObject::tr("%1 to %2").arg(label, formatLength(*after_, session_.unit()))
                   : QObject::tr("Unpin %1").arg(label));
  }
  DesignSession& session_;
  int index_;
  std::optional<double> before_, after_;
  int mergeKey_;
};

class SetParametersCommand : public QUndoCommand {
public:
  SetParametersCommand(DesignSession& session, PredictionParameters before,
                       PredictionParameters after)
      : QUndoCommand(QObject::tr("Change the prediction parameters")), session_(session),
        before_(before), after_(after) {}
  void undo() override { session_.applyParameters(before_); }
  void redo() override { session_.applyParameters(after_); }

private:
  DesignSession& session_;
  PredictionParameters before_, after_;
};

} // namespace

QString formatLength(double mm, render::LengthUnit unit, bool withUnit) {
  const QString number =
      QString::number(render::fromMillimetres(mm, unit), 'f', render::displayDecimals(unit));
  return withUnit ? number + " " + render::symbol(unit) : number;
}

LoadedModel prepareModel(std::shared_ptr<const Model> model, QString source) {
  LoadedModel loaded;
  loaded.predictor = std::make_shared<const Predictor>(model, true);
  loaded.measurer = std::make_shared<const Measurer>(model->faces, model->measurementSet);
  loaded.model = std::move(model);
  loaded.source = std::move(source);
  return loaded;
}

DesignSession::DesignSession(QObject* parent) : QObject(parent) {
  clock_.start();
  parameters_.stage1MeshInterval = 5; // intermediate stage-1 shapes without rebuilding every one
  connect(&worker_, &PredictionWorker::shapeReady, this, &DesignSession::onShape);
  connect(&worker_, &PredictionWorker::finished, this, &DesignSession::onFinished);
  connect(&worker_, &PredictionWorker::failed, this, &DesignSession::onFailed);
}

DesignSession::~DesignSession() {
  worker_.cancelAll();
}

const MeasurementDefinition& DesignSession::definition(int i) const {
  return model_.model->measurementSet.measurements.at(static_cast<std::size_t>(i));
}

void DesignSession::setModel(LoadedModel model) {
  // Keep the targets the new model shares with the old one, by name.
  std::map<std::string, double> kept;
  for (int i = 0; i < count(); ++i)
    if (targets_[std::size_t(i)]) kept[definition(i).name] = *targets_[std::size_t(i)];

  model_ = std::move(model);
  worker_.setModel(model_.predictor, model_.measurer);
  const Model& m = *model_.model;
  ranges_.assign(std::size_t(m.measurementCount()), {});
  targets_.assign(std::size_t(m.measurementCount()), std::nullopt);
  for (int i = 0; i < m.measurementCount(); ++i) {
    MeasurementRange& r = ranges_[std::size_t(i)];
    r.mean = m.measurementStatistics.mean(i);
    r.sd = std::sqrt(std::max(m.measurementStatistics.covariance(i, i), 0.0));
    r.low = std::max(r.mean - 4 * r.sd, 0.05 * r.mean);
    r.high = std::max(r.mean + 4 * r.sd, r.low + 1.0);
    if (const auto it = kept.find(definition(i).name); it != kept.end())
      targets_[std::size_t(i)] = it->second;
  }
  undo_.clear();
  shape_.reset();
  stage1Shape_.reset();
  result_.reset();
  shapeJob_ = 0;
  emit modelChanged();
  requestPrediction();
}

void DesignSession::setTarget(int i, std::optional<double> mm, int mergeKey) {
  if (i < 0 || i >= count()) return;
  const std::optional<double> before = targets_[std::size_t(i)];
  if (before == mm) return;
  undo_.push(new SetTargetCommand(*this, i, before, mm, mergeKey));
}

void DesignSession::applyTarget(int i, std::optional<double> mm) {
  targets_[std::size_t(i)] = mm;
  emit targetChanged(i);
  requestPrediction();
}

void DesignSession::resetAll() {
  if (std::none_of(targets_.begin(), targets_.end(), [](const auto& t) { return t.has_value(); }))
    return;
  undo_.beginMacro(tr("Reset all measurements"));
  for (int i = 0; i < count(); ++i)
    setTarget(i, std::nullopt);
  undo_.endMacro();
}

void DesignSession::setParameters(const PredictionParameters& parameters) {
  undo_.push(new SetParametersCommand(*this, parameters_, parameters));
}

void DesignSession::applyParameters(const PredictionParameters& parameters) {
  parameters_ = parameters;
  emit parametersChanged();
  requestPrediction();
}

QStringList DesignSession::applyDesign(const Design& design) {
  QStringList unknown;
  undo_.beginMacro(tr("Open design"));
  for (const auto& [name, value] : design.targets)
    if (model_.model->measurementSet.indexOf(name) < 0) unknown << QString::fromStdString(name);
  for (int i = 0; i < count(); ++i) {
    const auto it = design.targets.find(definition(i).name);
    setTarget(i, it == design.targets.end() ? std::nullopt : std::optional<double>(it->second));
  }
  PredictionParameters p = parameters_;
  p.method = design.parameters.method;
  p.l = design.parameters.l;
  p.lambda = design.parameters.lambda;
  p.s = design.parameters.s;
  p.maxIterations = design.parameters.maxIterations;
  setParameters(p);
  undo_.endMacro();
  setUnit(design.unit);
  return unknown;
}

Design DesignSession::design() const {
  Design d;
  d.model = hasModel() ? model_.model->name : std::string();
  for (int i = 0; i < count(); ++i)
    if (targets_[std::size_t(i)]) d.targets[definition(i).name] = *targets_[std::size_t(i)];
  d.parameters = parameters_;
  d.unit = unit_;
  return d;
}

void DesignSession::setUnit(render::LengthUnit unit) {
  if (unit == unit_) return;
  unit_ = unit;
  emit unitChanged();
}

void DesignSession::requestPrediction() {
  if (!hasModel()) return;
  latestRequest_ = worker_.request(targets_, parameters_);
  requestTimes_[latestRequest_] = clock_.elapsed();
  // Keep the bookkeeping small during long drags.
  while (requestTimes_.size() > 256)
    requestTimes_.erase(requestTimes_.begin());
  emit busyChanged(true);
}

qint64 DesignSession::requestTime(quint64 id) const {
  const auto it = requestTimes_.find(id);
  return it == requestTimes_.end() ? -1 : it->second;
}

void DesignSession::onShape(quint64 id, Stage stage, bool stageFinished,
                            std::shared_ptr<const Vertices> v) {
  // Shapes of older jobs than the one shown are stale; newer ones replace it even while a
  // still newer request waits, so that the body follows a drag.
  if (id < shapeJob_ || !v) return;
  shapeJob_ = id;
  shape_ = std::move(v);
  shapeStage_ = stage;
  if (stage == Stage::Stage1 && stageFinished) stage1Shape_ = shape_;
  if (stage == Stage::FeatureAnalysis) stage1Shape_.reset();
  emit shapeChanged(id, stage, stageFinished);
}

void DesignSession::onFinished(std::shared_ptr<const PredictionOutput> output) {
  if (output->id != latestRequest_) return; // superseded while it ran
  result_ = std::move(output);
  auto finalShape = std::make_shared<const Vertices>(result_->result.vertices);
  shapeJob_ = result_->id;
  shape_ = finalShape;
  stage1Shape_ = std::make_shared<const Vertices>(result_->result.stage1Vertices);
  shapeStage_ = result_->result.method == Method::Full  ? Stage::Stage2
                : result_->result.method == Method::Pca ? Stage::Stage1
                                                        : Stage::FeatureAnalysis;
  emit resultChanged();
  emit busyChanged(false);
}

void DesignSession::onFailed(quint64 id, QString message) {
  if (id != latestRequest_) return;
  emit predictionFailed(message);
  emit busyChanged(false);
}

} // namespace mensura::ui
