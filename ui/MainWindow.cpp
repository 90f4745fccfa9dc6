#include "ui/MainWindow.h"

#include <QLabel>

namespace mensura::ui {
MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Mensura");
  setCentralWidget(new QLabel("Mensura", this));
}
} // namespace mensura::ui
