#pragma once
// Answering a modal dialog from a GUI test: the code under test opens it and waits in its own
// event loop, so the answer comes from a timer of that loop, once the dialog shows.

#include <QApplication>
#include <QTimer>

namespace lps::test {

// Runs `open`, which shows a modal dialog and waits in it, and offers each modal `Dialog` that is
// up to `answer` (every 10 ms) until `answer` returns true: it answered (closed) the dialog.
template <typename Dialog, typename Open, typename Answer>
void answerModalDialog(Open&& open, Answer&& answer) {
  QTimer poll;
  poll.setInterval(10);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* dialog = qobject_cast<Dialog*>(QApplication::activeModalWidget());
    if (dialog && answer(dialog)) poll.stop();
  });
  poll.start();
  open();
}

}  // namespace lps::test
