#pragma once
// The class palette. Two modes:
// - benchmark: the schema's evaluated classes, numbered by learning id, plus "unlabelled".
//   Row n is learning class n, so the keys follow the numbers: Shift+1..9 and Shift+0 pick
//   classes 1-10, Ctrl+Shift+1..9 classes 11-19, Ctrl+Shift+0 "unlabelled".
// - all classes: every raw class of the loaded YAML (moving-car, lane-marking, other-object...).
//   The 19 benchmark classes keep their numbers and keys; the other raw classes follow in raw id
//   order as 20, 21, ... on Alt+Shift+1..9, 0 (20-29) and Ctrl+Alt+Shift+1..9, 0 (30-39).
// The palette always hands out raw ids, so a moving class stays moving through edits and saves.

#include <QDockWidget>
#include <QKeySequence>
#include <cstdint>
#include <vector>

#include "model/schema/LabelSchema.h"

class QCheckBox;
class QLabel;
class QListWidget;

namespace lps {

enum class PaletteMode { kBenchmark, kAllClasses };

struct PaletteEntry {
  uint32_t raw = 0;
  int number = 0;    // shown in the row and picked by the key; 0 = unlabelled
  QKeySequence key;  // empty past the 39th class
};

// The palette rows of a schema in a mode and their keys (the numbering above).
std::vector<PaletteEntry> paletteEntries(const LabelSchema& schema,
                                         PaletteMode mode = PaletteMode::kBenchmark);

class ClassPaletteDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ClassPaletteDock(QWidget* parent = nullptr);

  void setSchema(const LabelSchema& schema);
  // Keeps the current class when the new mode lists it, else picks the first row.
  void setMode(PaletteMode mode);
  PaletteMode mode() const { return mode_; }
  const std::vector<PaletteEntry>& entries() const { return entries_; }
  // Picks a raw class (ignored when it is not in the palette).
  void setCurrentClass(uint32_t raw);
  uint32_t currentClass() const { return current_; }
  QString currentText() const;

 signals:
  void currentClassChanged(uint32_t raw);
  void modeChanged(lps::PaletteMode mode);

 private:
  void rebuildRows();

  QListWidget* list_;
  QLabel* current_label_;
  QCheckBox* all_classes_;
  std::vector<PaletteEntry> entries_;
  LabelSchema schema_;
  PaletteMode mode_ = PaletteMode::kBenchmark;
  uint32_t current_ = 0;
};

}  // namespace lps
