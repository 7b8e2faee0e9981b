#pragma once
// `lps-studio --screenshot FILE.png DATASET`: open, wait for the scan, render, save, exit.

#include "StudioCommandLine.h"
#include "widgets/studio/MainWindow.h"

namespace lps {

// Exit code: 0 saved, 2 the input could not be opened or the file not written.
int runScreenshot(MainWindow& window, const StudioCommandLine& line);

}  // namespace lps
