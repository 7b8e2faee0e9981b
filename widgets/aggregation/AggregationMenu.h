#pragma once
// The main window's entry to the aggregated view: View -> "Aggregate scans..." asks for a window
// size and opens an AggregateWindow over that many scans of the current scan's sequence,
// starting at the current scan.

class QAction;
class QMenu;

namespace lps {

class StudioHost;

// Adds the action to `view_menu` (called once by the window); returns it for tests.
QAction* installAggregationAction(StudioHost* window, QMenu* view_menu);

}  // namespace lps
