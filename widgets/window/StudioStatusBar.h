#pragma once
// The window's status bar: scan name, point count, what is under the cursor, the active tool,
// warnings about the scan, and a busy indicator while a scan loads.

#include <QStatusBar>

class QLabel;
class QProgressBar;

namespace lps {

class StudioStatusBar : public QStatusBar {
  Q_OBJECT
 public:
  explicit StudioStatusBar(QWidget* parent = nullptr);

  void setScan(const QString& name, qulonglong points);
  void setCursorInfo(const QString& text);
  void setToolInfo(const QString& text);  // the active editing tool (and brush radius)
  void setLoading(const QString& what);   // empty = done
  // Problems that did not stop the scan (e.g. a label file that does not match); empty = none.
  void setWarning(const QString& text);
  QString warningText() const;
  QString scanText() const;
  QString pointsText() const;
  QString cursorText() const;
  QString toolText() const;
  bool isLoadingShown() const;

 private:
  QLabel* scan_;
  QLabel* points_;
  QLabel* cursor_;
  QLabel* tool_;
  QLabel* warning_;
  QProgressBar* progress_;
};

}  // namespace lps
