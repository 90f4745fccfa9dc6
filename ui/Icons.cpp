#include "ui/Icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace mensura::ui {

namespace {
QPixmap pin(const QColor& head, int size) {
  QPixmap p(size, size);
  p.fill(Qt::transparent);
  QPainter g(&p);
  g.setRenderHint(QPainter::Antialiasing);
  const double s = size / 16.0;
  g.setPen(QPen(QColor(90, 90, 90), 1.4 * s, Qt::SolidLine, Qt::RoundCap));
  g.drawLine(QPointF(8 * s, 8 * s), QPointF(3 * s, 14.5 * s)); // the needle
  g.setPen(QPen(head.darker(160), 0.8 * s));
  g.setBrush(head);
  g.drawEllipse(QPointF(10 * s, 6 * s), 4.2 * s, 4.2 * s);
  return p;
}
} // namespace

QIcon pinIcon() {
  QIcon icon;
  for (const int size : {16, 24, 32}) {
    icon.addPixmap(pin(QColor(205, 205, 205), size), QIcon::Normal, QIcon::Off);
    icon.addPixmap(pin(QColor(220, 50, 50), size), QIcon::Normal, QIcon::On);
  }
  return icon;
}

QIcon appIcon() {
  QIcon icon;
  for (const int size : {16, 32, 48, 64, 128, 256}) {
    QPixmap p(size, size);
    p.fill(Qt::transparent);
    QPainter g(&p);
    g.setRenderHint(QPainter::Antialiasing);
    const double s = size / 64.0;
    g.setPen(Qt::NoPen);
    g.setBrush(QColor(40, 80, 150));
    g.drawRoundedRect(QRectF(2 * s, 2 * s, 60 * s, 60 * s), 12 * s, 12 * s);
    g.setBrush(QColor(235, 210, 190));
    g.drawEllipse(QPointF(32 * s, 13 * s), 5.5 * s, 5.5 * s); // head
    QPainterPath body;
    body.moveTo(24 * s, 21 * s);
    body.lineTo(40 * s, 21 * s);
    body.lineTo(42 * s, 38 * s);
    body.lineTo(38 * s, 58 * s);
    body.lineTo(33.5 * s, 58 * s);
    body.lineTo(32 * s, 42 * s);
    body.lineTo(30.5 * s, 58 * s);
    body.lineTo(26 * s, 58 * s);
    body.lineTo(22 * s, 38 * s);
    body.closeSubpath();
    g.drawPath(body);
    g.setPen(QPen(QColor(80, 200, 90), 3 * s));
    g.setBrush(Qt::NoBrush);
    g.drawEllipse(QPointF(32 * s, 31 * s), 13 * s, 3.5 * s); // the measuring band
    icon.addPixmap(p);
  }
  return icon;
}

} // namespace mensura::ui
