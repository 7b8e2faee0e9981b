#include "widgets/actions/ActionTable.h"

#include <QAction>
#include <QActionGroup>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>

namespace lps {

ActionTable::ActionTable(ActionTableRows rows, QMainWindow* window, QToolBar* tool_bar)
    : rows_(std::move(rows)), window_(window) {
  QMap<QString, QActionGroup*> groups;
  int last_tool_group = 0;
  for (const ActionSpec& row : rows_) {
    auto* action = new QAction(row.text, window);
    action->setObjectName(row.id);
    action->setShortcuts(row.keys + row.extra_keys);
    action->setCheckable(row.kind != ActionSpec::Kind::kCommand);
    action->setChecked(row.checked);  // before the handler is connected: no call for the start
    if (!row.data.isEmpty()) action->setData(row.data);
    if (row.kind == ActionSpec::Kind::kChoice) {
      QActionGroup*& group = groups[row.group];
      if (!group) group = new QActionGroup(window);
      group->addAction(action);
    }
    if (row.handler) {
      if (row.kind == ActionSpec::Kind::kToggle) {
        QObject::connect(action, &QAction::toggled, window, row.handler);
      } else {
        QObject::connect(action, &QAction::triggered, window, row.handler);
      }
    }
    window->addAction(action);  // keys work whichever pane has the focus
    actions_.insert(row.id, action);
  }
  // Placed once all exist: the menu bar (made by the first menu) comes after them among the
  // window's children, as code and tests that search the window's actions expect.
  for (const ActionSpec& row : rows_) {
    QAction* action = actions_.value(row.id);
    if (!row.menu.isEmpty()) {
      QMenu* menu = menuFor(row.menu, row.separator_before);
      if (row.separator_before && !menu->actions().isEmpty()) menu->addSeparator();
      menu->addAction(action);
    }
    if (row.tool_bar > 0 && tool_bar) {
      if (last_tool_group != 0 && last_tool_group != row.tool_bar) tool_bar->addSeparator();
      tool_bar->addAction(action);
      last_tool_group = row.tool_bar;
    }
  }
}

QMenu* ActionTable::menuFor(const QString& path, bool separator_before) {
  if (QMenu* known = menus_.value(path)) return known;
  const int slash = path.lastIndexOf('/');
  QMenu* made = nullptr;
  if (slash < 0) {
    made = window_->menuBar()->addMenu(path);
  } else {
    QMenu* parent = menuFor(path.left(slash), false);
    // The row's separator goes before the new submenu, not into it.
    if (separator_before && !parent->actions().isEmpty()) parent->addSeparator();
    made = parent->addMenu(path.mid(slash + 1));
  }
  menus_.insert(path, made);
  return made;
}

QAction* ActionTable::action(const QString& id) const { return actions_.value(id); }

QMenu* ActionTable::menu(const QString& path) const { return menus_.value(path); }

bool ActionTable::contains(const QAction* action) const {
  for (const QAction* own : actions_) {
    if (own == action) return true;
  }
  return false;
}

}  // namespace lps
