// The changed-on-disk question both windows ask (widgets/editing/DiskChangeQuestion): the dialog
// shows the window's words, Save a copy is the default, and each button gives its answer; closing
// the dialog is "cancel".

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QMessageBox>
#include <QPushButton>
#include <functional>

#include "tests/widgets/ModalDialogs.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/editing/DiskChangeQuestion.h"

namespace lps {
namespace {

const DiskChangeQuestion kQuestion{"Files changed", "a.label changed on disk", "Keep theirs (x)",
                                   "Save copies (y)"};

// Asks kQuestion and, once its dialog shows, hands it to `answer` (which clicks or closes it);
// returns the answer and the dialog's texts as they were shown.
struct Asked {
  QString answer;
  QString title, text, default_button;
  QStringList buttons;
};
Asked askAndAnswer(const std::function<void(QMessageBox*)>& answer) {
  Asked asked;
  test::answerModalDialog<QMessageBox>(
      [&asked] { asked.answer = askAboutDiskChange(nullptr, kQuestion); },
      [&](QMessageBox* box) {
        asked.title = box->windowTitle();
        asked.text = box->text();
        for (QAbstractButton* button : box->buttons()) asked.buttons << button->text();
        if (box->defaultButton()) asked.default_button = box->defaultButton()->text();
        answer(box);
        return true;
      });
  return asked;
}

std::function<void(QMessageBox*)> click(const QString& text) {
  return [text](QMessageBox* box) {
    for (QAbstractButton* button : box->buttons()) {
      if (button->text() == text) return button->click();
    }
    ADD_FAILURE() << "no button " << text.toStdString();
    box->reject();
  };
}

TEST(DiskChangeQuestion, ShowsTheWindowsWordsWithSaveACopyAsTheDefault) {
  LPS_REQUIRE_DISPLAY();
  const Asked asked = askAndAnswer(click("Save copies (y)"));
  EXPECT_EQ(asked.title.toStdString(), "Files changed");
  EXPECT_EQ(asked.text.toStdString(), "a.label changed on disk");
  EXPECT_EQ(asked.default_button.toStdString(), "Save copies (y)");
  EXPECT_TRUE(asked.buttons.contains("Keep theirs (x)"));
  EXPECT_TRUE(asked.buttons.contains("Overwrite"));
  EXPECT_EQ(asked.buttons.size(), 4) << asked.buttons.join(", ").toStdString();  // and Cancel
  EXPECT_EQ(asked.answer.toStdString(), "copy");
}

TEST(DiskChangeQuestion, EachButtonGivesItsAnswerAndClosingIsCancel) {
  LPS_REQUIRE_DISPLAY();
  EXPECT_EQ(askAndAnswer(click("Keep theirs (x)")).answer.toStdString(), "theirs");
  EXPECT_EQ(askAndAnswer(click("Overwrite")).answer.toStdString(), "overwrite");
  EXPECT_EQ(askAndAnswer([](QMessageBox* box) { box->reject(); }).answer.toStdString(), "cancel");
}

}  // namespace
}  // namespace lps
