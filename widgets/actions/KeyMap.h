#pragma once
// The key map of an action table: one line per distinct help text, naming the keys of every row
// that has it. The F1 dialog shows it and README's key tables repeat it (a test compares them).

#include <QKeySequence>
#include <QList>
#include <QString>
#include <vector>

#include "widgets/actions/ActionSpec.h"

namespace lps {

struct KeyMapLine {
  QString keys;  // "Left / Right", "Ctrl+Shift+Z or Ctrl+Y", "Shift+1..9 / Shift+0"
  QString help;
};

// The keys of the rows of one line: rows apart by " / ", a row's alternatives by " or ", and a
// run of three or more rows whose single keys are consecutive digits with the same modifiers
// as "Alt+1..7".
QString keysText(const std::vector<QList<QKeySequence>>& keys_per_row);

// Rows with keys and help, grouped by help in the order the help texts first appear.
std::vector<KeyMapLine> keyMapLines(const ActionTableRows& rows);

// "keys: help", a line each.
QString keyMapText(const std::vector<KeyMapLine>& lines);

}  // namespace lps
