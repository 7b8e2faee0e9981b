#pragma once
// Builds a window's actions from its action table: one QAction per row, its keys working in
// every pane of the window, placed into the menu bar's menus (in row order) and the tool bar.

#include <QMap>
#include <QString>

#include "widgets/actions/ActionSpec.h"

class QAction;
class QMainWindow;
class QMenu;
class QToolBar;

namespace lps {

class ActionTable {
 public:
  // The actions belong to `window`; `tool_bar` may be null (then no row may ask for it).
  ActionTable(ActionTableRows rows, QMainWindow* window, QToolBar* tool_bar);

  const ActionTableRows& rows() const { return rows_; }
  QAction* action(const QString& id) const;  // null for an id no row has
  QMenu* menu(const QString& path) const;    // "&View/C&amera"; null when no row names it
  bool contains(const QAction* action) const;

 private:
  QMenu* menuFor(const QString& path, bool separator_before);

  ActionTableRows rows_;
  QMainWindow* window_;
  QMap<QString, QAction*> actions_;
  QMap<QString, QMenu*> menus_;
};

}  // namespace lps
