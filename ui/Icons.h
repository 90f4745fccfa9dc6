#pragma once
// The few icons the designer draws itself (Qt's SVG plugin is not a dependency).

#include <QIcon>

namespace mensura::ui {
QIcon pinIcon(); // a drawing pin: checked = pinned
QIcon appIcon(); // the application's icon (a body silhouette with a measuring band)
} // namespace mensura::ui
