#include "StudioCommandLine.h"

#include <QCommandLineParser>
#include <QRegularExpression>

namespace lps {

std::optional<StudioCommandLine> parseStudioCommandLine(const QStringList& arguments,
                                                        QString& error) {
  QCommandLineParser parser;
  parser.setApplicationDescription("LPS Studio: view LiDAR scans, range images and labels.");
  parser.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsOptions);
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("path", "SemanticKITTI dataset folder or one scan file.",
                               "[DATASET_DIR | SCAN]");
  const QCommandLineOption screenshot("screenshot", "Render the window to FILE.png and exit.",
                                      "FILE");
  const QCommandLineOption mode("mode",
                                "Colour mode: semantic, instance, range, intensity, confidence, "
                                "error.",
                                "MODE");
  const QCommandLineOption camera("camera", "Camera: birds-eye, driver or orbit.", "PRESET",
                                  "orbit");
  const QCommandLineOption size("size", "Window size for --screenshot.", "WxH", "1600x1000");
  const QCommandLineOption scan("scan", "Index of the scan to show first.", "INDEX", "0");
  const QCommandLineOption schema("schema", "Label schema YAML (semantic-kitti-api format).",
                                  "YAML");
  parser.addOptions({screenshot, mode, camera, size, scan, schema});
  // parse(), not process(): this runs before the QApplication exists, so that --help and bad
  // arguments work without a display.
  StudioCommandLine line;
  if (!parser.parse(arguments)) {
    error = parser.errorText();
    return std::nullopt;
  }
  if (parser.isSet("help")) {
    // QCommandLineParser::helpText() needs a QCoreApplication; this text does not.
    line.help_text = QString("Usage: lps-studio [options] [DATASET_DIR | SCAN]\n%1\n\n")
                         .arg(parser.applicationDescription());
    for (const QCommandLineOption& option : {screenshot, mode, camera, size, scan, schema}) {
      QString name = "--" + option.names().front();
      if (!option.valueName().isEmpty()) name += " " + option.valueName();
      line.help_text += QString("  %1%2\n").arg(name, -22).arg(option.description());
    }
    line.help_text += QString("  %1%2\n").arg("--help", -22).arg("Show this help.");
    line.help_text += QString("  %1%2\n").arg("--version", -22).arg("Show the version.");
    return line;
  }
  if (parser.isSet("version")) {
    line.help_text = "lps-studio " LPS_STUDIO_VERSION "\n";
    return line;
  }

  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1) {
    error = "expected at most one dataset folder or scan file";
    return std::nullopt;
  }
  if (!positional.isEmpty()) line.path = positional.front();
  line.screenshot_file = parser.value(screenshot);
  line.schema_path = parser.value(schema);
  if (parser.isSet(mode)) {
    ColourMode parsed;
    if (!parseColourMode(parser.value(mode).toStdString(), parsed)) {
      error = QString("unknown colour mode '%1'").arg(parser.value(mode));
      return std::nullopt;
    }
    line.mode = parsed;
  }
  const QString preset = parser.value(camera);
  if (preset == "birds-eye") {
    line.camera = CameraPreset::kBirdsEye;
  } else if (preset == "driver") {
    line.camera = CameraPreset::kDriver;
  } else if (preset == "orbit") {
    line.camera = CameraPreset::kOrbit;
  } else {
    error = QString("unknown camera '%1' (birds-eye, driver, orbit)").arg(preset);
    return std::nullopt;
  }
  const QRegularExpressionMatch m = QRegularExpression("^(\\d+)x(\\d+)$").match(parser.value(size));
  if (!m.hasMatch() || m.captured(1).toInt() < 200 || m.captured(2).toInt() < 200) {
    error = QString("--size wants WxH of at least 200x200, got '%1'").arg(parser.value(size));
    return std::nullopt;
  }
  line.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
  bool ok = false;
  line.scan_index = parser.value(scan).toInt(&ok);
  if (!ok || line.scan_index < 0) {
    error = QString("--scan wants a scan index, got '%1'").arg(parser.value(scan));
    return std::nullopt;
  }
  if (!line.screenshot_file.isEmpty() && line.path.isEmpty()) {
    error = "--screenshot needs a dataset folder or scan file";
    return std::nullopt;
  }
  return line;
}

}  // namespace lps
