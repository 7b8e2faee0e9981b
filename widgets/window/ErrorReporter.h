#pragma once
// Where the window's errors go: a signal anyone can observe (tests, logs), the last message
// kept, and, unless switched off, a non-modal dialog naming the file and the problem, so that a
// broken file never blocks the rest of the session.

#include <QObject>
#include <QPointer>
#include <QString>

class QMessageBox;
class QWidget;

namespace lps {

class ErrorReporter : public QObject {
  Q_OBJECT
 public:
  explicit ErrorReporter(QWidget* dialog_parent);

  void setDialogsEnabled(bool enabled) { dialogs_enabled_ = enabled; }
  bool dialogsEnabled() const { return dialogs_enabled_; }
  void report(const QString& file, const QString& message);
  const QString& lastMessage() const { return last_message_; }
  const QString& lastFile() const { return last_file_; }
  int count() const { return count_; }

 signals:
  void errorOccurred(QString file, QString message);

 private:
  QWidget* dialog_parent_;
  QPointer<QMessageBox> dialog_;
  bool dialogs_enabled_ = true;
  QString last_message_;
  QString last_file_;
  int count_ = 0;
};

}  // namespace lps
