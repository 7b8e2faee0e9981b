// The review dock: tables and figures equal the session's, a click on a scan row opens that scan
// with the error map painted on the range view, CSV and PNG export.

#include <QTableWidget>
#include <QTest>
#include <cstdlib>
#include <filesystem>

#include "model/review/ReviewCsv.h"
#include "tests/review/ReviewTestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/review/BorderIoUChart.h"
#include "widgets/review/ConfusionHeatMap.h"
#include "widgets/review/ReviewDock.h"

namespace lps {
namespace {

TEST(ReviewDock, OpensAReviewAndShowsTheErrorMapOfAClickedScan) {
  LPS_REQUIRE_DISPLAY();
  test::TempDir dir;
  const test::ReviewData data = test::makeReviewData(dir, 2);
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  window.resize(1400, 900);
  window.show();
  auto* dock = window.findChild<ReviewDock*>("ReviewDock");
  ASSERT_NE(dock, nullptr);
  QSignalSpy ready(dock, &ReviewDock::reviewReady);
  dock->openReview(ReviewOptions()
                       .datasetPath(data.dataset)
                       .predictionsPath(data.predictions)
                       .baselinePath(data.baseline));
  ASSERT_TRUE(ready.wait(60000));
  const ReviewSession* session = dock->session();
  ASSERT_NE(session, nullptr);

  // Scan table: worst PQ first, in percent.
  QTableWidget* scans = dock->scanTable();
  ASSERT_EQ(scans->rowCount(), 2);
  EXPECT_LE(scans->item(0, 1)->data(Qt::DisplayRole).toDouble(),
            scans->item(1, 1)->data(Qt::DisplayRole).toDouble());
  for (int row = 0; row < 2; ++row) {
    const int index = scans->item(row, 0)->data(Qt::UserRole).toInt();
    const double pq = session->scans()[static_cast<std::size_t>(index)].score.pq;
    EXPECT_NEAR(scans->item(row, 1)->data(Qt::DisplayRole).toDouble(), 100 * pq, 0.006);
  }
  EXPECT_EQ(dock->classTable()->rowCount(),
            static_cast<int>(session->prediction().scores.classes.size()));
  // Heat map: rows are GT classes; the share of GT class g predicted as p from the session's
  // matrix (confusion[p * k + g], the evaluated classes; the heat map's last column holds the
  // points predicted as an ignored class).
  const auto& confusion = session->prediction().scores.confusion;
  const ConfusionMatrix& matrix = dock->confusionMap()->matrix();
  const int k = dock->confusionMap()->classCount();
  ASSERT_EQ(k, static_cast<int>(session->prediction().scores.classes.size()));
  ASSERT_EQ(matrix.columns(), k + 1);
  for (int g = 0; g < k; ++g) {
    for (int p = 0; p < k; ++p) {
      ASSERT_EQ(matrix.at(g, p), confusion[static_cast<std::size_t>(p * k + g)]) << g << ", " << p;
    }
  }
  if (matrix.rowTotal(0) > 0) {
    EXPECT_DOUBLE_EQ(dock->confusionMap()->shade(0, 0),
                     double(matrix.at(0, 0)) / double(matrix.rowTotal(0)));
  }
  ASSERT_TRUE(session->prediction().border.has_value());
  EXPECT_EQ(dock->borderChart()->prediction().size(), session->prediction().border->classes.size());
  EXPECT_EQ(dock->borderChart()->baseline().size(), session->baseline()->border->classes.size());

  // A click on the second row opens its scan and paints the error map.
  QSignalSpy applied(dock, &ReviewDock::errorMapApplied);
  QSignalSpy shown(&window, &MainWindow::scanShown);
  const int index = scans->item(1, 0)->data(Qt::UserRole).toInt();
  QTest::mouseClick(scans->viewport(), Qt::LeftButton, {},
                    scans->visualItemRect(scans->item(1, 0)).center());
  ASSERT_TRUE(applied.count() > 0 || applied.wait(30000));
  EXPECT_EQ(applied.last().at(0).toInt(), index);
  const ReviewedScan& scan = session->scans()[static_cast<std::size_t>(index)];
  ASSERT_TRUE(window.currentScan());
  EXPECT_EQ(window.currentScan()->entry.frame, scan.pair.frame);
  auto gt = readLabelFile(scan.pair.gt_path);
  auto pred = readLabelFile(scan.pair.pred_path);
  auto base = readLabelFile(scan.baseline_path);
  ASSERT_TRUE(gt && pred && base);
  auto expected = classifyPointErrors(*gt, *pred, &*base, window.schema());
  ASSERT_TRUE(expected);
  EXPECT_EQ(dock->shownErrorMap().points, expected->points);
  // The range view shows each pixel in the error colour of its closest point.
  const RangeImage& image = window.currentScan()->image;
  const QImage& shown_image = window.rangeView()->image();
  ASSERT_EQ(shown_image.width(), image.width());
  const std::vector<Rgb> colours = errorMapColours(*expected);
  int checked = 0;
  for (int pixel = 0; pixel < image.pixelCount(); pixel += 7) {
    const int32_t point = image.closestPoint(pixel);
    if (point < 0) continue;
    const QColor c = shown_image.pixelColor(pixel % image.width(), pixel / image.width());
    const Rgb want = colours[static_cast<std::size_t>(point)];
    ASSERT_EQ(c.red(), want.r) << pixel;
    ASSERT_EQ(c.green(), want.g) << pixel;
    ASSERT_EQ(c.blue(), want.b) << pixel;
    ++checked;
  }
  EXPECT_GT(checked, 1000);

  // LPS_README_SCREENSHOTS=DIR keeps a picture of this state for the README.
  if (const char* shots = std::getenv("LPS_README_SCREENSHOTS")) {
    window.screenshot().save(QString(shots) + "/review-error-map.png");
  }

  // Exports.
  const std::string csv = dir.file("review.csv");
  ASSERT_TRUE(dock->exportCsv(QString::fromStdString(csv)));
  for (const std::string& path : reviewCsvPaths(csv)) EXPECT_TRUE(std::filesystem::exists(path));
  const QString png = QString::fromStdString(dir.file("views.png"));
  ASSERT_TRUE(dock->exportViewsPng(png));
  EXPECT_FALSE(QImage(png).isNull());
}

TEST(ReviewDock, ReportsAReviewThatCannotOpen) {
  LPS_REQUIRE_DISPLAY();
  test::TempDir dir;
  LpsStudioWindow window(test::studioSchema(),
                         StudioOptions().useSettings(false).errorDialogs(false));
  auto* dock = window.findChild<ReviewDock*>("ReviewDock");
  ASSERT_NE(dock, nullptr);
  QSignalSpy failed(dock, &ReviewDock::reviewFailed);
  dock->openReview(ReviewOptions().datasetPath(dir.file("none")).predictionsPath(dir.path()));
  ASSERT_TRUE(failed.wait(10000));
  EXPECT_FALSE(failed.first().at(0).toString().isEmpty());
  EXPECT_EQ(dock->session(), nullptr);
}

}  // namespace
}  // namespace lps
