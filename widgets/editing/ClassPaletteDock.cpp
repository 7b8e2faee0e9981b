#include "widgets/editing/ClassPaletteDock.h"

#include <QLabel>
#include <QListWidget>
#include <QPixmap>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace lps {

namespace {
constexpr int kRawRole = Qt::UserRole + 1;

QKeySequence paletteKey(int number) {
  // 1..10 -> Shift+1..Shift+0; 11..19 -> Ctrl+Shift+1..9; 0 (unlabelled) -> Ctrl+Shift+0.
  const int digit = number % 10;
  const int key = Qt::Key_0 + digit;
  int modifiers = Qt::SHIFT;
  if (number > 10 || number == 0) modifiers |= Qt::CTRL;
  return QKeySequence(modifiers + key);
}
}  // namespace

std::vector<PaletteEntry> paletteEntries(const LabelSchema& schema) {
  std::vector<PaletteEntry> out;
  for (int learning : schema.evaluatedClasses()) {
    if (learning <= 0 || learning > 19) continue;  // two banks of ten keys
    out.push_back({schema.toRaw(learning), learning, paletteKey(learning)});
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
  list_ = new QListWidget(body);
  layout->addWidget(current_label_);
  layout->addWidget(list_);
  setWidget(body);
  connect(list_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    if (item) setCurrentClass(item->data(kRawRole).toUInt());
  });
}

void ClassPaletteDock::setSchema(const LabelSchema& schema) {
  schema_ = schema;
  entries_ = paletteEntries(schema);
  QSignalBlocker block(list_);
  list_->clear();
  for (const PaletteEntry& e : entries_) {
    const Rgb c = schema.rawColor(e.raw);
    QPixmap pixmap(14, 14);
    pixmap.fill(QColor(c.r, c.g, c.b));
    auto* item =
        new QListWidgetItem(QIcon(pixmap), QString("%1  %2   (%3)")
                                               .arg(e.number, 2)
                                               .arg(QString::fromStdString(schema.rawName(e.raw)))
                                               .arg(e.key.toString(QKeySequence::NativeText)));
    item->setData(kRawRole, e.raw);
    list_->addItem(item);
  }
  setCurrentClass(entries_.empty() ? 0u : entries_.front().raw);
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
  current_label_->setText(tr("Current class: %1").arg(currentText()));
  if (changed) emit currentClassChanged(raw);
}

QString ClassPaletteDock::currentText() const {
  return QString::fromStdString(schema_.rawName(current_));
}

}  // namespace lps
