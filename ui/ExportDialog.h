#pragma once
// The designer's export dialog: the file (its extension picks glTF binary, STL, OBJ or PLY), the
// unit and the up axis (core/io/MeshExport.h: glTF is always metres with Y up, so those two are
// fixed for it), vertex normals, and the colour map as vertex colours where the format has
// them. Remembers the last choices.

#include "core/io/MeshExport.h"

#include <QDialog>

#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;

namespace mensura::ui {

struct ExportChoice {
  QString file;
  ExportOptions options; // colours unset: the caller has them
  bool colours = false;  // write the colour map shown as vertex colours
};

class ExportDialog : public QDialog {
  Q_OBJECT
public:
  // coloursShown: in, a colour map is on the body; wantColours: in, tick "colours" first;
  // setUp: in, the set's own up axis ("+z"), named in the "as the set has it" choice.
  ExportDialog(QWidget* parent, bool coloursShown, bool wantColours, const QString& setUp);

  // Shows the dialog; nullopt if cancelled.
  static std::optional<ExportChoice> ask(QWidget* parent, bool coloursShown, bool wantColours,
                                         const QString& setUp);

  ExportChoice choice() const;
  void setFile(const QString& file); // the format follows the extension
  void setUnit(LengthUnit unit);
  void setUp(ExportUp up);

  void accept() override; // remembers the choices

private:
  void onFormatChanged();
  void browse();

  QLineEdit* file_ = nullptr;
  QComboBox* format_ = nullptr;
  QComboBox* unit_ = nullptr;
  QComboBox* up_ = nullptr;
  QCheckBox* normals_ = nullptr;
  QCheckBox* colours_ = nullptr;
  QLabel* note_ = nullptr;
  bool coloursShown_ = false;
};

} // namespace mensura::ui
