#pragma once
// The class palette: the schema's evaluated classes, numbered by learning id, plus
// "unlabelled". Row n is learning class n, so the keys follow the numbers: Shift+1..9 and
// Shift+0 pick classes 1-10, Ctrl+Shift+1..9 classes 11-19, Ctrl+Shift+0 "unlabelled".

#include <QDockWidget>
#include <QKeySequence>
#include <cstdint>
#include <vector>

#include "model/schema/LabelSchema.h"

class QLabel;
class QListWidget;

namespace lps {

struct PaletteEntry {
  uint32_t raw = 0;
  int number = 0;  // learning id shown in the row; 0 = unlabelled
  QKeySequence key;
};

// The palette rows of a schema and their keys (the numbering above).
std::vector<PaletteEntry> paletteEntries(const LabelSchema& schema);

class ClassPaletteDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ClassPaletteDock(QWidget* parent = nullptr);

  void setSchema(const LabelSchema& schema);
  const std::vector<PaletteEntry>& entries() const { return entries_; }
  // Picks a raw class (ignored when it is not in the palette).
  void setCurrentClass(uint32_t raw);
  uint32_t currentClass() const { return current_; }
  QString currentText() const;

 signals:
  void currentClassChanged(uint32_t raw);

 private:
  QListWidget* list_;
  QLabel* current_label_;
  std::vector<PaletteEntry> entries_;
  LabelSchema schema_;
  uint32_t current_ = 0;
};

}  // namespace lps
