// ActionTable and KeyMap on small hand-made tables: which menus, submenus, separators and tool-bar
// groups the rows give, when handlers run (commands, toggles, choices), and how key-map lines
// write their keys.

#include <gtest/gtest.h>

#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>
#include <string>
#include <vector>

#include "tests/widgets/StudioTestSupport.h"
#include "widgets/actions/ActionTable.h"
#include "widgets/actions/KeyMap.h"

namespace lps {
namespace {

// The actions' texts, "|" for a separator, one string (readable when a check fails).
std::string texts(const QList<QAction*>& actions) {
  QStringList out;
  for (const QAction* action : actions) out << (action->isSeparator() ? "|" : action->text());
  return out.join(", ").toStdString();
}

TEST(ActionTable, BuildsMenusToolBarAndWindowKeysFromItsRows) {
  LPS_REQUIRE_DISPLAY();
  QMainWindow window;
  QToolBar* bar = window.addToolBar("bar");
  int opened = 0, picked_a = 0, picked_b = 0;
  std::vector<bool> grid_states;
  ActionTableRows rows;
  rows.push_back(ActionSpec("OpenAction", "&Open")
                     .key(QKeySequence("Ctrl+O"))
                     .inMenu("&File")
                     .toolBar(1)
                     .does([&] { ++opened; }));
  rows.push_back(ActionSpec("QuitAction", "&Quit").inMenu("&File").separated());
  rows.push_back(ActionSpec("ZoomAction", "Zoom").inMenu("&View"));
  rows.push_back(ActionSpec("AAction", "A")
                     .inMenu("&View/&Mode")
                     .separated()
                     .toolBar(2)
                     .choice("modes", true, [&] { ++picked_a; }));
  rows.push_back(
      ActionSpec("BAction", "B").inMenu("&View/&Mode").toolBar(2).choice("modes", false, [&] {
        ++picked_b;
      }));
  rows.push_back(
      ActionSpec("GridAction", "Grid").inMenu("&View").toolBar(2).toggle(true, [&](bool on) {
        grid_states.push_back(on);
      }));
  rows.push_back(ActionSpec("KeyOnlyAction", "Key only").key(QKeySequence("K")));
  ActionTable table(rows, &window, bar);

  EXPECT_EQ(texts(window.menuBar()->actions()), "&File, &View");
  EXPECT_EQ(texts(table.menu("&File")->actions()), "&Open, |, &Quit");
  // A's separator goes before the new submenu, in the View menu.
  EXPECT_EQ(texts(table.menu("&View")->actions()), "Zoom, |, &Mode, Grid");
  EXPECT_EQ(texts(table.menu("&View/&Mode")->actions()), "A, B");
  EXPECT_EQ(texts(bar->actions()), "&Open, |, A, B, Grid");
  EXPECT_EQ(table.menu("&Edit"), nullptr);

  QAction* key_only = table.action("KeyOnlyAction");
  ASSERT_NE(key_only, nullptr);
  EXPECT_TRUE(window.actions().contains(key_only));
  EXPECT_EQ(key_only->shortcut(), QKeySequence("K"));
  EXPECT_EQ(window.findChild<QAction*>("OpenAction"), table.action("OpenAction"));
  EXPECT_TRUE(table.contains(key_only));
  EXPECT_FALSE(table.contains(window.menuBar()->actions().front()));

  // The starting states call nothing.
  EXPECT_TRUE(table.action("AAction")->isChecked());
  EXPECT_TRUE(table.action("GridAction")->isChecked());
  EXPECT_EQ(picked_a + picked_b, 0);
  EXPECT_TRUE(grid_states.empty());

  table.action("OpenAction")->trigger();
  EXPECT_EQ(opened, 1);
  // A choice runs when picked, not when code checks it (or the group unchecks it).
  table.action("BAction")->trigger();
  EXPECT_EQ(picked_b, 1);
  EXPECT_FALSE(table.action("AAction")->isChecked());
  table.action("AAction")->setChecked(true);
  EXPECT_EQ(picked_a, 0);
  EXPECT_EQ(picked_b, 1);
  // A toggle follows its state, whoever sets it.
  table.action("GridAction")->setChecked(false);
  table.action("GridAction")->trigger();
  EXPECT_EQ(grid_states, std::vector<bool>({false, true}));
}

TEST(KeyMap, WritesRunsOfDigitKeysAlternativesAndSharedLines) {
  // The keys written for one single-key row per name.
  auto keys = [](std::initializer_list<const char*> names) {
    std::vector<QList<QKeySequence>> out;
    for (const char* name : names) out.push_back({QKeySequence(name)});
    return keysText(out).toStdString();
  };
  EXPECT_EQ(keys({"Alt+1", "Alt+2", "Alt+3"}), "Alt+1..3");
  EXPECT_EQ(keys({"Alt+1", "Alt+2"}), "Alt+1 / Alt+2");  // two are no run
  EXPECT_EQ(keys({"Shift+1", "Shift+2", "Shift+3", "Shift+4", "Shift+0"}), "Shift+1..4 / Shift+0");
  EXPECT_EQ(keys({"1", "2", "3", "F5", "F6", "F7"}), "1..3 / F5 / F6 / F7");
  EXPECT_EQ(keys({"Alt+1", "Ctrl+2", "Alt+3"}), "Alt+1 / Ctrl+2 / Alt+3");
  EXPECT_EQ(keys({"3", "4", "6"}), "3 / 4 / 6");
  EXPECT_EQ(keysText({{QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")}}).toStdString(),
            "Ctrl+Shift+Z or Ctrl+Y");

  ActionTableRows rows;
  rows.push_back(ActionSpec("Prev", "Previous").key(QKeySequence("Left")).describe("scans"));
  rows.push_back(ActionSpec("Quiet", "No words").key(QKeySequence("Q")));
  rows.push_back(ActionSpec("NoKey", "No key").describe("nothing to press"));
  rows.push_back(ActionSpec("Undo", "Undo").key(QKeySequence("Ctrl+Z")).describe("undo"));
  rows.push_back(ActionSpec("Next", "Next").key(QKeySequence("Right")).describe("scans"));
  const std::vector<KeyMapLine> lines = keyMapLines(rows);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].keys.toStdString(), "Left / Right");
  EXPECT_EQ(lines[0].help.toStdString(), "scans");
  EXPECT_EQ(lines[1].keys.toStdString(), "Ctrl+Z");
  EXPECT_EQ(keyMapText(lines).toStdString(), "Left / Right: scans\nCtrl+Z: undo");
}

}  // namespace
}  // namespace lps
