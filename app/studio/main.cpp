// lps-studio: the LPS Studio main window. See StudioCommandLine.h for the command line.

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <cstdio>

#include "ScreenshotMode.h"
#include "StudioCommandLine.h"
#include "app/studio/StudioFeatures.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/nuscenes/NuScenesSchema.h"
#include "model/schema/LabelSchema.h"

int main(int argc, char** argv) {
  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
  QString error;
  const auto line = lps::parseStudioCommandLine(arguments, error);
  if (!line) {
    std::fprintf(stderr, "lps-studio: %s\n", qPrintable(error));
    return 2;
  }
  if (!line->help_text.isEmpty()) {
    std::printf("%s", qPrintable(line->help_text));
    return 0;
  }

  // VTK's GL view needs its surface format before the application exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("lps-studio");
  QApplication::setOrganizationName("LPS Studio");
  QApplication::setApplicationVersion(LPS_STUDIO_VERSION);
  // A nuScenes scan opens with the nuScenes schema unless one is given.
  const bool nuscenes =
      lps::detectPointCloudFormat(line->path.toStdString()) == lps::PointCloudFormat::kNuScenesBin;
  const std::string schema_path = !line->schema_path.isEmpty() ? line->schema_path.toStdString()
                                  : nuscenes                   ? lps::nuScenesSchemaPath()
                                                               : lps::defaultSchemaPath();
  lps::Result<lps::LabelSchema> schema = lps::LabelSchema::load(schema_path);
  if (!schema) {
    std::fprintf(stderr, "lps-studio: %s\n", schema.message().c_str());
    return 2;
  }

  const bool screenshot = !line->screenshot_file.isEmpty();
  // A screenshot run must not depend on (or change) the user's saved window layout.
  // Scripted sessions answer the editing prompts through the environment instead of a dialog:
  // LPS_STUDIO_UNSAVED=save|discard|cancel, LPS_STUDIO_RECOVER=recover|discard.
  lps::LpsStudioWindow window(std::move(schema.value()),
                              lps::StudioOptions()
                                  .useSettings(!screenshot)
                                  .errorDialogs(!screenshot)
                                  .unsavedAnswer(qEnvironmentVariable("LPS_STUDIO_UNSAVED"))
                                  .recoveryAnswer(qEnvironmentVariable("LPS_STUDIO_RECOVER")));
  if (screenshot) return lps::runScreenshot(window, *line);

  window.show();
  if (!line->path.isEmpty()) {
    window.openPath(line->path, line->scan_index);
  } else {
    window.reopenLastScan();  // where the last session stopped
  }
  if (line->mode) window.setColourMode(*line->mode);
  return QApplication::exec();
}
