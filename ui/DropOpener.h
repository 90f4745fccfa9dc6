#pragma once
// Drag and drop onto the designer's window: accepts local files and folders it can open
// (ui/OpenTarget.h) and hands each dropped one to `open`, sets and models first, so that a
// design dropped with its set opens once the set's model has loaded.

#include <QObject>
#include <QStringList>

#include <functional>

class QMimeData;
class QWidget;

namespace mensura::ui {

class DropOpener : public QObject {
  Q_OBJECT
public:
  // target: in, the widget that takes the drops (made to accept them; the opener is its child)
  // open:   in, called with each path, in the order to open them
  DropOpener(QWidget* target, std::function<void(const QString&)> open);

  // The local paths of `data` the designer can open, sets and models first.
  static QStringList openablePaths(const QMimeData* data);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  std::function<void(const QString&)> open_;
};

} // namespace mensura::ui
