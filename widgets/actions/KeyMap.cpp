#include "widgets/actions/KeyMap.h"

#include <QStringList>

namespace lps {

namespace {

QString keyText(const QKeySequence& key) { return key.toString(QKeySequence::PortableText); }

// A key written as modifiers and one digit ("Alt+3", "3"): its digit, else -1.
int digitOf(const QString& key) {
  if (key.isEmpty() || !key.back().isDigit()) return -1;
  if (key.size() > 1 && key[key.size() - 2] != '+') return -1;
  return key.back().digitValue();
}

}  // namespace

QString keysText(const std::vector<QList<QKeySequence>>& keys_per_row) {
  QStringList parts;
  std::size_t i = 0;
  while (i < keys_per_row.size()) {
    const QList<QKeySequence>& keys = keys_per_row[i];
    // The longest run of single digit keys, one apart, with the same modifiers.
    std::size_t end = i;
    if (keys.size() == 1 && digitOf(keyText(keys.front())) >= 0) {
      const QString first = keyText(keys.front());
      const QString modifiers = first.left(first.size() - 1);
      int digit = digitOf(first);
      end = i + 1;
      while (end < keys_per_row.size() && keys_per_row[end].size() == 1) {
        const QString next = keyText(keys_per_row[end].front());
        if (next.left(next.size() - 1) != modifiers || digitOf(next) != digit + 1) break;
        ++digit;
        ++end;
      }
      if (end - i >= 3) {
        parts << QString("%1%2..%3").arg(modifiers).arg(digitOf(first)).arg(digit);
        i = end;
        continue;
      }
    }
    QStringList alternatives;
    for (const QKeySequence& key : keys) alternatives << keyText(key);
    parts << alternatives.join(" or ");
    ++i;
  }
  return parts.join(" / ");
}

std::vector<KeyMapLine> keyMapLines(const ActionTableRows& rows) {
  QStringList helps;
  std::vector<std::vector<QList<QKeySequence>>> keys;
  for (const ActionSpec& row : rows) {
    if (row.keys.isEmpty() || row.help.isEmpty()) continue;
    int line = helps.indexOf(row.help);
    if (line < 0) {
      helps << row.help;
      keys.emplace_back();
      line = helps.size() - 1;
    }
    keys[static_cast<std::size_t>(line)].push_back(row.keys);
  }
  std::vector<KeyMapLine> lines;
  for (int k = 0; k < helps.size(); ++k) {
    lines.push_back({keysText(keys[static_cast<std::size_t>(k)]), helps[k]});
  }
  return lines;
}

QString keyMapText(const std::vector<KeyMapLine>& lines) {
  QStringList text;
  for (const KeyMapLine& line : lines) text << QString("%1: %2").arg(line.keys, line.help);
  return text.join('\n');
}

}  // namespace lps
