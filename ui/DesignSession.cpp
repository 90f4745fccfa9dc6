#include "ui/DesignSession.h"

#include "core/io/MeasurementTargetsFile.h"
#include "core/model/TargetRange.h"
#include "ui/DisplayValue.h"

#include <QUndoCommand>

#include <algorithm>
#include <cmath>

namespace mensura::ui {

namespace {

// One measurement's target, and with the symmetry link its other side's, in one step.
class SetTargetCommand : public QUndoCommand {
public:
  struct Change {
    int index;
    std::optional<double> before, after;
  };
  SetTargetCommand(DesignSession& session, std::vector<Change> changes, int mergeKey)
      : session_(session), changes_(std::move(changes)), mergeKey_(mergeKey) {
    updateText();
  }
  void undo() override { apply(false); }
  void redo() override { apply(true); }
  int id() const override { return mergeKey_ ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const SetTargetCommand*>(other);
    if (!o || o->mergeKey_ != mergeKey_ || o->changes_.size() != changes_.size()) return false;
    for (std::size_t c = 0; c < changes_.size(); ++c)
      if (o->changes_[c].index != changes_[c].index) return false;
    for (std::size_t c = 0; c < changes_.size(); ++c) changes_[c].after = o->changes_[c].after;
    updateText();
    return true;
  }

private:
  void apply(bool forward) {
    std::vector<std::pair<int, std::optional<double>>> targets;
    for (const Change& c : changes_) targets.emplace_back(c.index, forward ? c.after : c.before);
    session_.applyTargets(targets);
  }
  void updateText() {
    const Change& c = changes_.front();
    const MeasurementDefinition& d = session_.definition(c.index);
    const QString label = QString::fromStdString(d.label) +
                          (changes_.size() > 1 ? QObject::tr(" (both sides)") : QString());
    setText(c.after ? QObject::tr("%1 to %2").arg(label, formatValue(d, *c.after, session_.unit()))
                    : QObject::tr("Unpin %1").arg(label));
  }
  DesignSession& session_;
  std::vector<Change> changes_;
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

QString formatLength(double mm, LengthUnit unit, bool withUnit) {
  const QString number =
      QString::number(fromMillimetres(mm, unit), 'f', displayDecimals(unit));
  return withUnit ? number + " " + symbol(unit) : number;
}

MeasurementRange sliderRange(const Model& model, int i) {
  MeasurementRange r;
  r.mean = model.measurementStatistics.mean(i);
  r.sd = std::sqrt(std::max(model.measurementStatistics.covariance(i, i), 0.0));
  r.low = std::max(r.mean - 4 * r.sd, 0.05 * r.mean);
  r.high = std::max(r.mean + 4 * r.sd, r.low + 1.0);
  return r;
}

LoadedModel prepareModel(std::shared_ptr<const Model> model, QString source) {
  LoadedModel loaded;
  loaded.predictor = std::make_shared<const Predictor>(model, true);
  loaded.model = std::move(model);
  loaded.source = std::move(source);
  return loaded;
}

DesignSession::DesignSession(QObject* parent) : QObject(parent) {
  clock_.start();
  // Stage 1's end shape only: rebuilding a mesh every few of its iterations cost the worker 7 %
  // of its time in the latency probe, for shapes it mostly dropped (one per shapeInterval).
  parameters_.stage1MeshInterval = 0;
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
  worker_.setModel(model_.predictor);
  const Model& m = *model_.model;
  ranges_.assign(std::size_t(m.measurementCount()), {});
  targets_.assign(std::size_t(m.measurementCount()), std::nullopt);
  for (int i = 0; i < m.measurementCount(); ++i) {
    ranges_[std::size_t(i)] = sliderRange(m, i);
    if (const auto it = kept.find(definition(i).name); it != kept.end())
      targets_[std::size_t(i)] = it->second;
  }
  // The training subjects' Mahalanobis distances, for typicalityPercentile.
  {
    const MeasurementStatistics& st = m.measurementStatistics;
    const double ridge = 1e-6 * st.covariance.trace() / std::max<Eigen::Index>(st.covariance.rows(), 1);
    measurementCovariance_.compute(st.covariance +
                                   ridge * Eigen::MatrixXd::Identity(st.covariance.rows(), st.covariance.cols()));
    trainingDistances_.clear();
    for (Eigen::Index s = 0; s < m.trainingMeasurements.rows(); ++s) {
      const Eigen::VectorXd d = m.trainingMeasurements.row(s).transpose() - st.mean;
      trainingDistances_.push_back(std::sqrt(std::max(d.dot(measurementCovariance_.solve(d)), 0.0)));
    }
    std::sort(trainingDistances_.begin(), trainingDistances_.end());
  }
  // The other side of every "_left" / "_right" pair.
  otherSide_.assign(std::size_t(m.measurementCount()), -1);
  for (int i = 0; i < m.measurementCount(); ++i)
    otherSide_[std::size_t(i)] = m.measurementSet.otherSideOf(i);
  undo_.clear();
  shape_.reset();
  stage1Shape_.reset();
  result_.reset();
  shapeJob_ = 0;
  emit modelChanged();
  requestPrediction();
}

double DesignSession::currentValue(int i) const {
  if (const auto& t = targets_.at(std::size_t(i))) return *t;
  if (result_) return result_->result.measurements.at(std::size_t(i)).target; // inferred
  return range(i).mean;
}

int DesignSession::indexOf(const std::string& name) const {
  return hasModel() ? model_.model->measurementSet.indexOf(name) : -1;
}

QString DesignSession::targetProblem(int i, double mm) const {
  const MeasurementDefinition& d = definition(i);
  const std::string why =
      targetRangeProblem(mm, i, &model_.model->measurementStatistics, d.isMass());
  return why.empty() ? QString()
                     : QString::fromStdString((d.label.empty() ? d.name : d.label) + " " + why);
}

void DesignSession::setTarget(int i, std::optional<double> mm, int mergeKey) {
  if (i < 0 || i >= count()) return;
  if (mm && !targetProblem(i, *mm).isEmpty()) return; // a typo or another unit, not a body
  std::vector<SetTargetCommand::Change> changes{{i, targets_[std::size_t(i)], mm}};
  if (const int other = symmetric_ ? otherSide(i) : -1; other >= 0)
    changes.push_back({other, targets_[std::size_t(other)], mm});
  if (std::all_of(changes.begin(), changes.end(), [](const auto& c) { return c.before == c.after; }))
    return;
  undo_.push(new SetTargetCommand(*this, std::move(changes), mergeKey));
}

void DesignSession::setTargetUnlinked(int i, std::optional<double> mm) {
  if (targets_[std::size_t(i)] == mm) return;
  if (mm && !targetProblem(i, *mm).isEmpty()) return;
  undo_.push(new SetTargetCommand(*this, {{i, targets_[std::size_t(i)], mm}}, 0));
}

void DesignSession::applyTarget(int i, std::optional<double> mm) {
  applyTargets({{i, mm}});
}

void DesignSession::applyTargets(const std::vector<std::pair<int, std::optional<double>>>& changes) {
  for (const auto& [i, mm] : changes) targets_[std::size_t(i)] = mm;
  for (const auto& [i, mm] : changes) emit targetChanged(i);
  requestPrediction();
}

int DesignSession::otherSide(int i) const {
  return i >= 0 && std::size_t(i) < otherSide_.size() ? otherSide_[std::size_t(i)] : -1;
}

void DesignSession::setSymmetric(bool on) {
  if (on == symmetric_) return;
  symmetric_ = on;
  emit symmetricChanged(on);
}

void DesignSession::setPopulationSex(AnsurGroup sex) {
  if (sex == populationSex_) return;
  populationSex_ = sex;
  emit populationSexChanged();
}

double DesignSession::typicalityPercentile(const Eigen::VectorXd& measurements) const {
  if (!hasModel() || trainingDistances_.empty() ||
      measurements.size() != model_.model->measurementStatistics.mean.size())
    return 0.0;
  const Eigen::VectorXd d = measurements - model_.model->measurementStatistics.mean;
  const double distance = std::sqrt(std::max(d.dot(measurementCovariance_.solve(d)), 0.0));
  const auto closer = std::lower_bound(trainingDistances_.begin(), trainingDistances_.end(), distance);
  return 100.0 * double(closer - trainingDistances_.begin()) / double(trainingDistances_.size());
}

std::optional<double> DesignSession::percentile(int i, double value) const {
  if (i < 0 || i >= count()) return std::nullopt;
  const std::string column = ansurColumnOf(definition(i));
  if (column.empty()) return std::nullopt;
  return ansurPercentile(populationSex_, column, value);
}

void DesignSession::resetAll() {
  if (std::none_of(targets_.begin(), targets_.end(), [](const auto& t) { return t.has_value(); }))
    return;
  undo_.beginMacro(tr("Reset all measurements"));
  for (int i = 0; i < count(); ++i)
    setTargetUnlinked(i, std::nullopt);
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
    // As saved: a design may be asymmetric whatever the link.
    const auto it = design.targets.find(definition(i).name);
    setTargetUnlinked(i, it == design.targets.end() ? std::nullopt : std::optional<double>(it->second));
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

void DesignSession::setUnit(LengthUnit unit) {
  if (unit == unit_) return;
  unit_ = unit;
  emit unitChanged();
}

void DesignSession::requestPrediction() {
  if (!hasModel()) return;
  const qint64 asked = clock_.elapsed(); // before request(), which draws feature analysis
  latestRequest_ = worker_.request(targets_, parameters_);
  requestTimes_[latestRequest_] = asked;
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
