#include "widgets/editing/ClassPaletteDock.h"

#include <QCheckBox>
#include <QLabel>
#include <QListWidget>
#include <QPixmap>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <set>

namespace lps {

namespace {
constexpr int kRawRole = Qt::UserRole + 1;
constexpr int kBenchmarkKeys = 19;  // two banks of ten keys, the second's 0 is "unlabelled"
constexpr int kLastKeyedNumber = 39;

QKeySequence paletteKey(int number) {
  // 1..10 -> Shift+1..Shift+0; 11..19 -> Ctrl+Shift+1..9; 0 (unlabelled) -> Ctrl+Shift+0;
  // 20..29 -> Alt+Shift+1..0; 30..39 -> Ctrl+Alt+Shift+1..0.
  if (number < 0 || number > kLastKeyedNumber) return QKeySequence();
  int modifiers = Qt::SHIFT;
  int digit = number % 10;
  if (number > kBenchmarkKeys) {
    const int bank = (number - 20) / 10;
    digit = ((number - 20) % 10 + 1) % 10;
    modifiers |= Qt::ALT;
    if (bank == 1) modifiers |= Qt::CTRL;
  } else if (number > 10 || number == 0) {
    modifiers |= Qt::CTRL;
  }
  return QKeySequence(modifiers + Qt::Key_0 + digit);
}
}  // namespace

std::vector<PaletteEntry> paletteEntries(const LabelSchema& schema, PaletteMode mode) {
  std::vector<PaletteEntry> out;
  std::set<uint32_t> listed = {0u};
  for (int learning : schema.evaluatedClasses()) {
    if (learning <= 0 || learning > kBenchmarkKeys) continue;
    out.push_back({schema.toRaw(learning), learning, paletteKey(learning)});
    listed.insert(schema.toRaw(learning));
  }
  if (mode == PaletteMode::kAllClasses) {
    int number = kBenchmarkKeys + 1;
    for (const auto& [raw, name] : schema.rawNames()) {
      if (listed.count(raw)) continue;
      out.push_back({raw, number, paletteKey(number)});
      ++number;
    }
  }
  out.push_back({0u, 0, paletteKey(0)});
  return out;
}

ClassPaletteDock::ClassPaletteDock(QWidget* parent) : QDockWidget(tr("Palette"), parent) {
  setObjectName("ClassPaletteDock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  current_label_ = new QLabel(body);
  current_label_->setObjectName("CurrentClassLabel");
  current_label_->setWordWrap(true);  // a long class name must not widen the dock
  all_classes_ = new QCheckBox(tr("All classes (moving, lane-marking, ...)"), body);
  all_classes_->setObjectName("PaletteAllClasses");
  all_classes_->setToolTip(tr("Off: the 19 benchmark classes; on: every class of the schema"));
  list_ = new QListWidget(body);
  layout->addWidget(current_label_);
  layout->addWidget(all_classes_);
  layout->addWidget(list_);
  setWidget(body);
  connect(list_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    if (item) setCurrentClass(item->data(kRawRole).toUInt());
  });
  connect(all_classes_, &QCheckBox::toggled, this,
          [this](bool on) { setMode(on ? PaletteMode::kAllClasses : PaletteMode::kBenchmark); });
}

void ClassPaletteDock::setSchema(const LabelSchema& schema) {
  schema_ = schema;
  current_ = 0;
  rebuildRows();
  setCurrentClass(entries_.empty() ? 0u : entries_.front().raw);
}

void ClassPaletteDock::setMode(PaletteMode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  {
    QSignalBlocker block(all_classes_);
    all_classes_->setChecked(mode == PaletteMode::kAllClasses);
  }
  const uint32_t keep = current_;
  rebuildRows();
  bool listed = false;
  for (const PaletteEntry& e : entries_) listed = listed || e.raw == keep;
  current_ = listed ? keep : ~0u;  // forces the label (and, when it changed, the signal)
  setCurrentClass(listed ? keep : entries_.front().raw);
  emit modeChanged(mode);
}

void ClassPaletteDock::rebuildRows() {
  entries_ = paletteEntries(schema_, mode_);
  QSignalBlocker block(list_);
  list_->clear();
  const bool all = mode_ == PaletteMode::kAllClasses;
  for (const PaletteEntry& e : entries_) {
    const Rgb c = schema_.rawColour(e.raw);
    QPixmap pixmap(14, 14);
    pixmap.fill(QColor(c.r, c.g, c.b));
    QString text =
        QString("%1  %2").arg(e.number, 2).arg(QString::fromStdString(schema_.rawName(e.raw)));
    if (all) text += QString(" [%1]").arg(e.raw);  // the raw id the label file gets
    if (!e.key.isEmpty()) text += QString("   (%1)").arg(e.key.toString(QKeySequence::NativeText));
    auto* item = new QListWidgetItem(QIcon(pixmap), text);
    item->setData(kRawRole, e.raw);
    list_->addItem(item);
  }
}

void ClassPaletteDock::setCurrentClass(uint32_t raw) {
  int row = -1;
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    if (entries_[k].raw == raw) row = static_cast<int>(k);
  }
  if (row < 0) return;
  const bool changed = raw != current_;
  current_ = raw;
  {
    QSignalBlocker block(list_);
    list_->setCurrentRow(row);
  }
  current_label_->setText(tr("Current class: %1 (%2)").arg(currentText()).arg(raw));
  if (changed) emit currentClassChanged(raw);
}

QString ClassPaletteDock::currentText() const {
  return QString::fromStdString(schema_.rawName(current_));
}

}  // namespace lps
