#include "ui/DropOpener.h"

#include "ui/OpenTarget.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QUrl>
#include <QWidget>

#include <algorithm>

namespace mensura::ui {

DropOpener::DropOpener(QWidget* target, std::function<void(const QString&)> open)
    : QObject(target), open_(std::move(open)) {
  target->setAcceptDrops(true);
  target->installEventFilter(this);
}

QStringList DropOpener::openablePaths(const QMimeData* data) {
  std::vector<OpenTarget> targets;
  if (data && data->hasUrls())
    for (const QUrl& url : data->urls())
      if (url.isLocalFile())
        if (const OpenTarget t = classifyOpenTarget(url.toLocalFile()); t.kind != OpenKind::Unknown)
          targets.push_back(t);
  // Models load in the background; what needs one (a design, a reference) comes after.
  std::stable_sort(targets.begin(), targets.end(), [](const OpenTarget& a, const OpenTarget& b) {
    const auto first = [](OpenKind k) { return k == OpenKind::TrainingSet || k == OpenKind::Model; };
    return first(a.kind) && !first(b.kind);
  });
  QStringList paths;
  for (const OpenTarget& t : targets) paths << t.path;
  return paths;
}

bool DropOpener::eventFilter(QObject* watched, QEvent* event) {
  switch (event->type()) {
  case QEvent::DragEnter:
  case QEvent::DragMove: {
    auto* drag = static_cast<QDragMoveEvent*>(event);
    if (!openablePaths(drag->mimeData()).isEmpty()) {
      drag->acceptProposedAction();
      return true;
    }
    return false;
  }
  case QEvent::Drop: {
    auto* drop = static_cast<QDropEvent*>(event);
    const QStringList paths = openablePaths(drop->mimeData());
    if (paths.isEmpty()) return false;
    drop->acceptProposedAction();
    for (const QString& path : paths) open_(path);
    return true;
  }
  default:
    return QObject::eventFilter(watched, event);
  }
}

} // namespace mensura::ui
