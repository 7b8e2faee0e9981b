#pragma once
// One row of a window's action table: what the action is called, its keys, where it sits (menu,
// tool bar), what it does, and how the key map (F1, README's key tables) describes it. The table
// is the one place these are written; ActionTable builds the QActions, menus and tool bar from
// it and KeyMap the key map.

#include <QKeySequence>
#include <QList>
#include <QString>
#include <functional>
#include <utility>
#include <vector>

#include "model/core/ChainedSetter.h"

namespace lps {

struct ActionSpec {
  // kCommand: a click runs the handler. kToggle: a checkable setting, the handler follows its
  // state (also when code sets it). kChoice: one of an exclusive group (`group`); the handler runs
  // when the user (or trigger()) picks it, not when code checks it.
  enum class Kind { kCommand, kToggle, kChoice };

  QString id;    // the QAction's object name, unique in the window (tests find actions by it)
  QString text;  // menu text, with its & mnemonic
  QList<QKeySequence> keys;        // the documented keys; the first is the one menus show
  QList<QKeySequence> extra_keys;  // the same keys as another keyboard delivers them (undocumented)
  QString menu;                    // "&View/C&amera": menu and submenu; empty: a key of the window
  bool separator_before = false;   // in its menu (before a new submenu: in the parent menu)
  int tool_bar = 0;                // tool-bar group, a separator between groups; 0: not on it
  Kind kind = Kind::kCommand;
  bool checked = false;  // the initial state of a toggle or choice
  QString group;         // kChoice: the exclusive group's name
  QString data;          // QAction::data (a colour mode's name, read by the review and tests)
  std::function<void(bool)> handler;  // gets the checked state (false for a command)
  // The key map's words for the keys; rows with the same words share one line. Empty: not in
  // the key map (an action without keys).
  QString help;

  ActionSpec(QString id_, QString text_) : id(std::move(id_)), text(std::move(text_)) {}
  ActionSpec& key(const QKeySequence& k) {
    keys << k;
    return *this;
  }
  LPS_SETTER(extraKeys, extra_keys)
  LPS_SETTER(inMenu, menu)
  ActionSpec& separated() {
    separator_before = true;
    return *this;
  }
  LPS_SETTER(toolBar, tool_bar)
  ActionSpec& toggle(bool on, std::function<void(bool)> follow) {
    kind = Kind::kToggle;
    checked = on;
    handler = std::move(follow);
    return *this;
  }
  ActionSpec& choice(const QString& group_name, bool on, const std::function<void()>& pick) {
    kind = Kind::kChoice;
    group = group_name;
    checked = on;
    handler = [pick](bool) { pick(); };
    return *this;
  }
  ActionSpec& does(const std::function<void()>& run) {
    handler = [run](bool) { run(); };
    return *this;
  }
  LPS_SETTER(withData, data)
  LPS_SETTER(describe, help)
};

using ActionTableRows = std::vector<ActionSpec>;

}  // namespace lps
