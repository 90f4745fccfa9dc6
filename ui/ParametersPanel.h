#pragma once
// The prediction parameters (paper §4.3), with the paper's defaults and a line on each: the
// method (fa, pca, full), l (the clamp of the shape weights), lambda (stage-2 smoothness), s
// (relinearisations) and the iteration limit. Every change is one undoable edit.

#include "ui/DesignSession.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace mensura::ui {

class ParametersPanel : public QWidget {
  Q_OBJECT
public:
  explicit ParametersPanel(DesignSession& session, QWidget* parent = nullptr);

private:
  void refresh();
  void edited();

  DesignSession& session_;
  QComboBox* method_;
  QDoubleSpinBox* l_;
  QDoubleSpinBox* lambda_;
  QSpinBox* s_;
  QSpinBox* iterations_;
  bool updating_ = false;
};

} // namespace mensura::ui
