#pragma once
// Dock listing the review comments of the scan on screen (author, time, text, how many points
// and whether a view was kept). Activating one asks for its point selection and camera to be
// restored; it only reports: widgets/workflow/ProjectReview does the restoring.

#include <QDockWidget>
#include <vector>

#include "model/workflow/ProjectDatabase.h"

class QLabel;
class QListWidget;

namespace lps {

class ScanCommentsDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit ScanCommentsDock(QWidget* parent = nullptr);

  // The comments of `scan`, oldest first (empty: none, or no database).
  void setComments(const QString& scan, std::vector<ScanComment> comments);
  const std::vector<ScanComment>& comments() const { return comments_; }
  int commentCount() const { return static_cast<int>(comments_.size()); }
  QString rowText(int row) const;
  // What a click on row `row` does.
  void activate(int row);

 signals:
  void commentActivated(const ScanComment& comment);

 private:
  QLabel* heading_;
  QListWidget* list_;
  std::vector<ScanComment> comments_;
};

}  // namespace lps
