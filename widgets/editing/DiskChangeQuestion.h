#pragma once
// The question a save asks when a label file changed on disk since it was read (another window,
// annotator or program saved it): keep theirs, overwrite, or save the edits beside it as a copy.
// The main window and the aggregation window ask it with their own words.

#include <QString>

class QWidget;

namespace lps {

struct DiskChangeQuestion {
  QString title;
  QString text;
  QString theirs_button = QStringLiteral("Keep theirs");
  QString copy_button = QStringLiteral("Save a copy");
};

// A modal dialog (Save a copy the default): "theirs", "overwrite", "copy", or "cancel" when it
// was closed.
QString askAboutDiskChange(QWidget* parent, const DiskChangeQuestion& question);

}  // namespace lps
