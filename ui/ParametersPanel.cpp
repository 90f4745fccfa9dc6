#include "ui/ParametersPanel.h"

#include "core/fit/PredictionParameterTable.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace mensura::ui {

namespace {
// The range, the unit and the help of a parameter from the one table the predictor checks.
const ParameterRange& rowOf(const char* name) {
  return *findParameterRange(name);
}

template <class Box> void applyRange(Box* box, const char* name) {
  const ParameterRange& row = rowOf(name);
  using Value = decltype(box->minimum()); // int for QSpinBox, double for QDoubleSpinBox
  box->setRange(static_cast<Value>(row.min), static_cast<Value>(row.max));
  box->setObjectName(name); // the parameter's name: tests and scripts find the box by it
  box->setToolTip(QString::fromUtf8(row.help) + " (" + QString::fromStdString(row.rangeText()) +
                  ")");
}

QLabel* explanation(const QString& text, QWidget* parent) {
  auto* label = new QLabel(text, parent);
  label->setWordWrap(true);
  QFont f = label->font();
  f.setPointSizeF(f.pointSizeF() * 0.9);
  label->setFont(f);
  label->setStyleSheet("color: palette(mid);");
  return label;
}
} // namespace

ParametersPanel::ParametersPanel(DesignSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  layout->addLayout(form);
  const PredictionParameters defaults;

  method_ = new QComboBox(this);
  method_->addItem(tr("full: shape space, then vertices"), int(Method::Full));
  method_->addItem(tr("pca: shape space only"), int(Method::Pca));
  method_->addItem(tr("fa: feature analysis only"), int(Method::FeatureAnalysis));
  form->addRow(tr("Method"), method_);
  form->addRow(explanation(tr("fa maps the measurements linearly to a body (instant). pca then "
                              "fits the measurements in the space of the training bodies "
                              "(stage 1). full also moves single vertices (stage 2) to meet "
                              "them exactly, which may give shapes no training body had."),
                           this));

  l_ = new QDoubleSpinBox(this);
  applyRange(l_, "l");
  l_->setSingleStep(0.5);
  l_->setDecimals(1);
  l_->setSuffix(tr(" SD"));
  form->addRow(tr("Clamp l (default %1)").arg(defaults.l), l_);
  form->addRow(explanation(tr("How far from the average body each shape component may go, in "
                              "standard deviations of the training set. Lower keeps the body "
                              "typical; higher lets extreme targets be met."),
                           this));

  lambda_ = new QDoubleSpinBox(this);
  applyRange(lambda_, "lambda");
  lambda_->setSingleStep(0.05);
  lambda_->setDecimals(3);
  form->addRow(tr("Smoothness \u03bb (default %1)").arg(defaults.lambda), lambda_);
  form->addRow(explanation(tr("Stage 2 weight of keeping the surface as smooth as the stage-1 "
                              "body, against meeting the measurements. Higher is smoother and "
                              "less exact."),
                           this));

  s_ = new QSpinBox(this);
  applyRange(s_, "s");
  form->addRow(tr("Relinearisations s (default %1)").arg(defaults.s), s_);
  form->addRow(explanation(tr("How often geodesic paths and circumference hulls are recomputed "
                              "on the changing body within each stage."),
                           this));

  iterations_ = new QSpinBox(this);
  applyRange(iterations_, "maxIterations");
  form->addRow(tr("Iteration limit (default %1)").arg(defaults.maxIterations), iterations_);
  form->addRow(explanation(tr("The most optimiser iterations per relinearisation."), this));

  auto* reset = new QPushButton(tr("Restore the paper's defaults"), this);
  layout->addWidget(reset);
  layout->addStretch(1);

  for (QDoubleSpinBox* b : {l_, lambda_}) {
    b->setKeyboardTracking(false);
    connect(b, &QDoubleSpinBox::valueChanged, this, &ParametersPanel::edited);
  }
  for (QSpinBox* b : {s_, iterations_}) {
    b->setKeyboardTracking(false);
    connect(b, &QSpinBox::valueChanged, this, &ParametersPanel::edited);
  }
  connect(method_, &QComboBox::currentIndexChanged, this, &ParametersPanel::edited);
  connect(reset, &QPushButton::clicked, this, [this] {
    PredictionParameters p = session_.parameters();
    const PredictionParameters d;
    p.method = d.method;
    p.l = d.l;
    p.lambda = d.lambda;
    p.s = d.s;
    p.maxIterations = d.maxIterations;
    session_.setParameters(p);
  });
  connect(&session_, &DesignSession::parametersChanged, this, &ParametersPanel::refresh);
  refresh();
}

void ParametersPanel::refresh() {
  updating_ = true;
  const PredictionParameters& p = session_.parameters();
  method_->setCurrentIndex(method_->findData(int(p.method)));
  l_->setValue(p.l);
  lambda_->setValue(p.lambda);
  s_->setValue(p.s);
  iterations_->setValue(p.maxIterations);
  const bool fitting = p.method != Method::FeatureAnalysis;
  s_->setEnabled(fitting);
  iterations_->setEnabled(fitting);
  lambda_->setEnabled(p.method == Method::Full);
  updating_ = false;
}

void ParametersPanel::edited() {
  if (updating_) return;
  PredictionParameters p = session_.parameters();
  p.method = static_cast<Method>(method_->currentData().toInt());
  p.l = l_->value();
  p.lambda = lambda_->value();
  p.s = s_->value();
  p.maxIterations = iterations_->value();
  session_.setParameters(p);
}

} // namespace mensura::ui
