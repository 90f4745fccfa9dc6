// mensura: the designer (placeholder window until the GUI issue lands).
#include "ui/MainWindow.h"

#include <QApplication>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  mensura::ui::MainWindow window;
  window.show();
  return app.exec();
}
