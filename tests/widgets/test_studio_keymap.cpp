// The main window's action table against README's key tables, both ways: every action with keys
// stands in a README row with the same keys and words, and no README row names a key the table
// lacks or words it gives another key. README is read here on its own terms: the `| key | action
// |` tables of the sections "The GUI" and "Annotation editing", a key cell split at " / " and
// " or ", and "Mod+a..b" meaning Mod+a, Mod+a+1, ..., Mod+b.

#include <gtest/gtest.h>

#include <QRegularExpression>
#include <QStringList>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "app/studio/StudioFeatures.h"
#include "tests/support/TestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/actions/ActionTable.h"

namespace lps {
namespace {

struct ReadmeKeyRow {
  int line = 0;
  QString keys;
  QString words;
};

bool isKeySection(const std::string& heading) {
  return heading.rfind("## The GUI", 0) == 0 || heading.rfind("## Annotation editing", 0) == 0;
}

std::vector<ReadmeKeyRow> readmeKeyRows() {
  std::ifstream in(test::sourcePath("README.md"));
  EXPECT_TRUE(in.good()) << "README.md not found";
  std::vector<ReadmeKeyRow> rows;
  bool in_section = false, in_table = false;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (text.rfind("## ", 0) == 0) in_section = isKeySection(text);
    if (text.rfind("|", 0) != 0) {
      in_table = false;
      continue;
    }
    if (text == "| key | action |") {
      in_table = in_section;
      continue;
    }
    if (!in_table || text.rfind("|---", 0) == 0) continue;
    const QStringList cells = QString::fromStdString(text).split('|');
    // "| keys | words |" splits into "", " keys ", " words ", "".
    EXPECT_EQ(cells.size(), 4) << "README.md:" << line << ": " << text;
    if (cells.size() != 4) continue;
    rows.push_back({line, cells[1].trimmed(), cells[2].trimmed()});
  }
  return rows;
}

QStringList expandKeys(const QString& cell) {
  static const QRegularExpression range("^(.*)(\\d)\\.\\.(\\d)$");
  QStringList keys;
  for (const QString& part : cell.split(" / ")) {
    for (const QString& alternative : part.split(" or ")) {
      const QRegularExpressionMatch match = range.match(alternative);
      if (!match.hasMatch()) {
        keys << alternative.trimmed();
        continue;
      }
      for (int digit = match.captured(2).toInt(); digit <= match.captured(3).toInt(); ++digit) {
        keys << match.captured(1) + QString::number(digit);
      }
    }
  }
  return keys;
}

TEST(StudioKeyMap, ReadmeKeyTablesMatchTheActionTable) {
  LPS_REQUIRE_DISPLAY();
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  std::map<QString, QString> words_of_key;  // the table's documented keys
  for (const ActionSpec& row : window.actionTable().rows()) {
    for (const QKeySequence& key : row.keys) {
      const QString text = key.toString(QKeySequence::PortableText);
      EXPECT_FALSE(row.help.isEmpty()) << row.id.toStdString() << " has keys but no words";
      EXPECT_EQ(words_of_key.count(text), 0u) << text.toStdString() << " is on two actions";
      words_of_key[text] = row.help;
    }
  }
  ASSERT_GT(words_of_key.size(), 40u);  // the window's own keys and the palette's

  const std::vector<ReadmeKeyRow> readme = readmeKeyRows();
  ASSERT_GT(readme.size(), 20u);
  std::map<QString, QString> readme_words;
  for (const ReadmeKeyRow& row : readme) {
    for (const QString& key : expandKeys(row.keys)) {
      auto found = words_of_key.find(key);
      if (found == words_of_key.end()) {
        ADD_FAILURE() << "README.md:" << row.line << ": " << key.toStdString()
                      << " is no key of the action table";
        continue;
      }
      EXPECT_EQ(row.words.toStdString(), found->second.toStdString())
          << "README.md:" << row.line << ": the words for " << key.toStdString();
      readme_words[key] = row.words;
    }
  }
  for (const auto& [key, words] : words_of_key) {
    EXPECT_EQ(readme_words.count(key), 1u)
        << key.toStdString() << " (" << words.toStdString() << ") is in no README key table";
  }
  // F1 shows the same lines; the tool 4 it once left out among them.
  const QString f1 = window.keyMapText();
  for (const ReadmeKeyRow& row : readme) {
    EXPECT_TRUE(f1.contains(row.keys + ": " + row.words)) << row.keys.toStdString();
  }
  EXPECT_TRUE(f1.contains("4: region fill (range image)"));
}

}  // namespace
}  // namespace lps
