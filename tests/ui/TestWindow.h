#pragma once
// The designer's window as the window tests use it: shown, at a given size, not interactive
// (errors go to stderr and errorReported, never to a dialog that would wait for a click).

#include "ui/MainWindow.h"

#include <QtTest>

#include <memory>

namespace mensura::test {

// Check QTest::qWaitForWindowExposed(window.get()) before driving it.
inline std::unique_ptr<ui::MainWindow> shownWindow(QSize size = {1000, 700}) {
  auto window = std::make_unique<ui::MainWindow>();
  window->setInteractive(false);
  window->resize(size);
  window->show();
  return window;
}

} // namespace mensura::test
