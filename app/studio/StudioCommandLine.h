#pragma once
// The command line of lps-studio:
//   lps-studio [DATASET_DIR | SCAN] [--screenshot FILE.png [--mode MODE] [--camera PRESET]
//              [--size WxH] [--scan INDEX]] [--schema YAML]

#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>

#include "model/viewing/CameraPresets.h"
#include "model/viewing/ColourMode.h"

namespace lps {

struct StudioCommandLine {
  QString path;             // dataset folder or scan file; empty = start empty
  QString screenshot_file;  // non-empty: render to this file and exit
  std::optional<ColourMode> mode;
  CameraPreset camera = CameraPreset::kOrbit;
  QSize size{1600, 1000};
  int scan_index = 0;
  QString schema_path;  // empty = the shipped SemanticKITTI schema
  QString help_text;    // non-empty for --help / --version: print it and exit
};

#define LPS_STUDIO_VERSION "0.1.0"

// Parses the raw arguments (argv, program name first); on error returns a message and no value.
std::optional<StudioCommandLine> parseStudioCommandLine(const QStringList& arguments,
                                                        QString& error);

}  // namespace lps
