#pragma once
// Placeholder main window until the designer lands (GUI issue).
#include <QMainWindow>

namespace mensura::ui {
class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
};
} // namespace mensura::ui
