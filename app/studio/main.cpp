// lps-studio: opens a scan given on the command line and shows its range image.

#include <QApplication>
#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

#include "model/colouring/PointColouring.h"
#include "model/io/LabelFile.h"
#include "model/io/PointCloudReaders.h"
#include "model/io/ResourcePaths.h"
#include "model/projection/ScanProjector.h"
#include "widgets/rangeview/RangeImageView.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("LPS Studio");
  QMainWindow window;
  auto* view = new lps::RangeImageView(&window);
  window.setCentralWidget(view);
  window.resize(1400, 400);
  const QStringList args = QApplication::arguments();
  if (args.size() > 1) {
    const std::string path = args[1].toStdString();
    auto scan = lps::readPointCloud(path);
    if (!scan) {
      QMessageBox::critical(&window, "LPS Studio", QString::fromStdString(scan.message()));
    } else {
      const auto projected = lps::projectScan(*scan, lps::ProjectionConfig());
      std::vector<lps::Rgb> colors = lps::scalarColors(lps::pointRanges(*scan), 0.f, 80.f);
      window.statusBar()->showMessage(
          QString("%1: %2 points").arg(args[1]).arg(static_cast<qulonglong>(scan->size())));
      view->setImage(lps::rangeImageColors(projected.image, colors), projected.image.height(),
                     projected.image.width());
    }
  }
  window.show();
  return QApplication::exec();
}
