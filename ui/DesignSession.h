#pragma once
// The state of the designer, without widgets: the loaded model, the targets (pinned
// measurements), the prediction parameters, the undo stack that records every edit, and the
// prediction worker with the shapes it returns. The widgets show this state and edit it only
// through it, so tests can drive the same paths a user does.

#include "core/fit/Predictor.h"
#include "core/measure/MeasurementDefinition.h"
#include "core/population/AnsurPercentiles.h"
#include "ui/Design.h"
#include "ui/PredictionWorker.h"

#include <QElapsedTimer>
#include <QObject>
#include <QUndoStack>

#include <Eigen/Cholesky>

#include <map>
#include <memory>
#include <optional>

namespace mensura::ui {

// The slider range of one measurement, from the training distribution.
struct MeasurementRange {
  double mean = 0, sd = 0;  // mm
  double low = 0, high = 0; // mean -+ 4 sd, at least a little above 0
  bool contains(double mm) const { return mm >= low && mm <= high; }
};

// The designer's one source of slider ranges (the plausible-range policy: the model
// population's +-4 SD). Every range the UI shows comes from here, so that a policy in core can
// replace it in one place.
MeasurementRange sliderRange(const Model& model, int measurement);

// A loaded model with what predicting and drawing on it needs, built once (off the GUI thread:
// the predictor factorises the stage-2 system).
struct LoadedModel {
  std::shared_ptr<const Model> model;
  std::shared_ptr<const Predictor> predictor;
  QString source; // "built-in population", a folder or a model file, for the title bar
};
LoadedModel prepareModel(std::shared_ptr<const Model> model, QString source);

class DesignSession : public QObject {
  Q_OBJECT
public:
  explicit DesignSession(QObject* parent = nullptr);
  ~DesignSession() override;

  // Replaces the model: targets that the new model also has (by name) are kept, the undo
  // history is cleared, and a prediction starts.
  void setModel(LoadedModel model);
  bool hasModel() const { return model_.model != nullptr; }
  const Model& model() const { return *model_.model; }
  const LoadedModel& loadedModel() const { return model_; }
  int count() const { return hasModel() ? model_.model->measurementCount() : 0; }
  const MeasurementRange& range(int i) const { return ranges_.at(static_cast<std::size_t>(i)); }
  const MeasurementDefinition& definition(int i) const;

  // Edits; each is one undo step. Slider drags pass the same non-zero mergeKey for every step of
  // one drag, so that a drag undoes as one edit. With the symmetry link on, a left or right
  // measurement sets its other side too, in the same step.
  const Targets& targets() const { return targets_; }
  // What measurement i shows: its target, else the value the latest result inferred, else the
  // training mean (mm, or kg for a mass).
  double currentValue(int i) const;
  // The index of the measurement of that name, or -1.
  int indexOf(const std::string& name) const;
  // Sets (or with nullopt unsets) the target of measurement i, and of its other side when left
  // and right are linked. A value outside the accepted range (core/model/TargetRange) is not
  // set; targetProblem says why.
  void setTarget(int i, std::optional<double> mm, int mergeKey = 0);
  // Why mm is refused as the target of measurement i ("Stature 50000 mm is absurd for this
  // model (...)"), or empty when it is accepted.
  QString targetProblem(int i, double mm) const;
  void resetAll(); // unpins every measurement
  const PredictionParameters& parameters() const { return parameters_; }
  void setParameters(const PredictionParameters& parameters);
  // Applies a saved design (one undo step). Names the model does not have are returned.
  QStringList applyDesign(const Design& design);
  Design design() const;
  QUndoStack* undoStack() { return &undo_; }

  // Left/right link (on by default): the measurement of the other side ("..._left" and
  // "..._right"), or -1.
  bool symmetric() const { return symmetric_; }
  void setSymmetric(bool on);
  int otherSide(int i) const;

  // The ANSUR II group the sliders' percentiles refer to: the sex of the population.
  AnsurGroup populationSex() const { return populationSex_; }
  void setPopulationSex(AnsurGroup sex);
  // The value's percentile (0..100) in that group of ANSUR II, or nullopt for a measurement
  // without an ANSUR II column.
  std::optional<double> percentile(int i, double value) const;

  // How unusual a body is among the training subjects: the share (0..100) of them whose
  // measurements lie closer to the training mean than `measurements` do, by Mahalanobis
  // distance under the training measurements' covariance (lightly regularised: left and right
  // may be identical). measurements: in, one per model measurement (mm).
  double typicalityPercentile(const Eigen::VectorXd& measurements) const;

  // Display unit (a view setting: not undoable, remembered by the main window).
  LengthUnit unit() const { return unit_; }
  void setUnit(LengthUnit unit);

  // What the worker returned. shape(): the newest shape shown; result(): the newest final one.
  std::shared_ptr<const Vertices> shape() const { return shape_; }
  Stage shapeStage() const { return shapeStage_; }
  std::shared_ptr<const Vertices> stage1Shape() const { return stage1Shape_; }
  std::shared_ptr<const PredictionOutput> result() const { return result_; }
  // True when the result is that of the latest request (nothing newer is pending).
  bool isFinal() const { return result_ && result_->id == latestRequest_; }
  PredictionWorker& worker() { return worker_; }

  // Latency bookkeeping: when each request was made (ms on a session clock).
  qint64 requestTime(quint64 id) const;
  qint64 now() const { return clock_.elapsed(); }
  quint64 latestRequest() const { return latestRequest_; }

  // Internal (used by the undo commands): set without recording.
  void applyTarget(int i, std::optional<double> mm);
  void applyTargets(const std::vector<std::pair<int, std::optional<double>>>& changes);
  void applyParameters(const PredictionParameters& parameters);

signals:
  void modelChanged();
  void targetChanged(int i);
  void parametersChanged();
  void unitChanged();
  void symmetricChanged(bool on);
  void populationSexChanged();
  // A newer shape is available (stage, and whether it is the last of its stage).
  void shapeChanged(quint64 id, mensura::Stage stage, bool stageFinished);
  void resultChanged(); // a final result (of the latest request) arrived
  void predictionFailed(QString message);
  void busyChanged(bool busy);

public slots:
  void requestPrediction();

private:
  void onShape(quint64 id, Stage stage, bool stageFinished, std::shared_ptr<const Vertices> v);
  void onFinished(std::shared_ptr<const PredictionOutput> output);
  void onFailed(quint64 id, QString message);

  void setTargetUnlinked(int i, std::optional<double> mm);

  LoadedModel model_;
  std::vector<MeasurementRange> ranges_;
  std::vector<int> otherSide_;
  Eigen::LDLT<Eigen::MatrixXd> measurementCovariance_;
  std::vector<double> trainingDistances_; // sorted
  bool symmetric_ = true;
  AnsurGroup populationSex_ = AnsurGroup::Mixed;
  Targets targets_;
  PredictionParameters parameters_;
  LengthUnit unit_ = LengthUnit::Centimetre;
  QUndoStack undo_;
  PredictionWorker worker_;

  std::shared_ptr<const Vertices> shape_, stage1Shape_;
  Stage shapeStage_ = Stage::FeatureAnalysis;
  quint64 shapeJob_ = 0;
  std::shared_ptr<const PredictionOutput> result_;
  quint64 latestRequest_ = 0;
  QElapsedTimer clock_;
  std::map<quint64, qint64> requestTimes_;
};

// "Chest circumference to 98.0 cm" and the like, for undo texts and the status bar.
QString formatLength(double mm, LengthUnit unit, bool withUnit = true);

} // namespace mensura::ui
