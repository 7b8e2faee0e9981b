#include "widgets/editing/PaletteKeyActions.h"

#include <QObject>
#include <map>

#include "widgets/editing/ClassPaletteDock.h"
#include "widgets/editing/PaletteKeys.h"

namespace lps {

namespace {

constexpr int kBenchmarkClasses = 19;  // numbers past it are in the all-classes palette only

// The classes one set of modifiers picks: numbered ones and, maybe, unlabelled (number 0).
struct KeyBank {
  int lowest = 0, highest = 0;
  uint32_t lowest_raw = 0, highest_raw = 0;
  bool unlabelled = false;
};

QString bankHelp(const KeyBank& bank, const LabelSchema& schema) {
  if (bank.lowest == 0) return QObject::tr("unlabelled");
  const QString first = QString::fromStdString(schema.rawName(bank.lowest_raw));
  const QString last = QString::fromStdString(schema.rawName(bank.highest_raw));
  QString help = bank.lowest > kBenchmarkClasses
                     ? QObject::tr("all-classes palette: classes %1-%2 (%3 ... %4)")
                     : QObject::tr("palette classes %1-%2 (%3 ... %4)");
  help = help.arg(bank.lowest).arg(bank.highest).arg(first, last);
  return bank.unlabelled ? QObject::tr("%1, unlabelled").arg(help) : help;
}

}  // namespace

ActionTableRows paletteKeyRows(const LabelSchema& schema,
                               const std::function<void(uint32_t raw)>& pick) {
  const std::vector<PaletteEntry> entries = paletteEntries(schema, PaletteMode::kAllClasses);
  std::map<int, KeyBank> banks;  // by the keys' modifiers
  for (const PaletteEntry& entry : entries) {
    if (entry.key.isEmpty()) continue;
    KeyBank& bank = banks[entry.key[0] & Qt::KeyboardModifierMask];
    if (entry.number == 0) {
      bank.unlabelled = true;
      continue;
    }
    if (bank.lowest == 0 || entry.number < bank.lowest) {
      bank.lowest = entry.number;
      bank.lowest_raw = entry.raw;
    }
    if (entry.number > bank.highest) {
      bank.highest = entry.number;
      bank.highest_raw = entry.raw;
    }
  }
  ActionTableRows rows;
  for (const PaletteEntry& entry : entries) {
    if (entry.key.isEmpty()) continue;
    const uint32_t raw = entry.raw;
    rows.push_back(
        ActionSpec(QString("PaletteClass%1Action").arg(raw),
                   QObject::tr("Class %1").arg(QString::fromStdString(schema.rawName(raw))))
            .key(entry.key)
            .extraKeys(withUsSymbol(entry.key).mid(1))  // Shift+digit as a US keyboard sends it
            .does([pick, raw] { pick(raw); })
            .describe(bankHelp(banks[entry.key[0] & Qt::KeyboardModifierMask], schema)));
  }
  return rows;
}

}  // namespace lps
