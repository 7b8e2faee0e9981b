#pragma once
// The main window's Review menu (failure review and pseudo-label curation), made on first use.

class QMenu;

namespace lps {

class MainWindow;

QMenu* reviewMenu(MainWindow* window);

// Adds the review and curation docks with their menu entries (called once by the window).
void installModelWorkflowDocks(MainWindow* window);

}  // namespace lps
