// The failure review in the window: opening a review and clicking a scan in its table switch the
// colour mode everywhere (the views' colours, the legend, the Colour-by actions of tool bar and
// menu), the scan on screen when the review opened included; the confusion matrix's cells equal
// a brute-force count of (GT class, predicted class) pairs, its rows sum to 1, and a click on a
// cell selects exactly that pair's points in both views.

#include <QAction>
#include <QCheckBox>
#include <QDialog>
#include <QLabel>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "model/io/LabelFile.h"
#include "tests/review/ReviewTestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/cloudview/PointCloudView.h"
#include "widgets/rangeview/ColourLegend.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/review/ConfusionHeatMap.h"
#include "widgets/review/ReviewDock.h"
#include "widgets/selection/ViewSelectionModel.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

// QTRY_VERIFY for GoogleTest: processes events until `condition` holds (QTest's own QTRY_*
// macros report through a QTest run, which these executables do not have).
#define WAIT_UNTIL(condition, timeout_ms) \
  ASSERT_TRUE(QTest::qWaitFor([&] { return bool(condition); }, timeout_ms)) << #condition

// Simulated scans with a prediction: every 9th point road on every scan; on the scans after
// 000000 also every 11th point unlabelled and every 23rd an id the learning map lacks, so the
// "predicted unlabelled" column has points on those scans only.
struct ReviewedDataset {
  std::string dataset, predictions;
};

ReviewedDataset makeData(const test::TempDir& dir) {
  ReviewedDataset d;
  d.dataset = dir.file("sim");
  const test::CommandResult r = test::runCommand(test::lpsBinary() + " simulate --out " +
                                                 d.dataset + " --sequences 08 --scans 3 --seed 5");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  d.predictions = dir.file("pred");
  const fs::path labels = fs::path(d.dataset) / "sequences" / "08" / "labels";
  const fs::path out = fs::path(d.predictions) / "sequences" / "08" / "predictions";
  fs::create_directories(out);
  for (const auto& file : fs::directory_iterator(labels)) {
    auto l = readLabelFile(file.path().string());
    EXPECT_TRUE(l) << l.message();
    if (!l) continue;
    const bool first = file.path().stem() == "000000";
    for (std::size_t i = 0; i < l->size(); ++i) {
      if (i % 9 == 0) l->set(i, 40u, 0u);
      if (!first && i % 11 == 0) l->set(i, 0u, 0u);
      if (!first && i % 23 == 0) l->set(i, 999u, 0u);
    }
    EXPECT_TRUE(writeLabelFile((out / file.path().filename()).string(), *l));
  }
  return d;
}

std::string labelPath(const std::string& root, const std::string& folder,
                      const std::string& frame) {
  return (fs::path(root) / "sequences" / "08" / folder / (frame + ".label")).string();
}

// The learning class the benchmark evaluates a label as (unknown ids are class 0), and its
// column: position among the evaluated classes, else the last (predicted as ignored).
int columnOfLabel(const LabelSchema& schema, uint32_t label) {
  int c = schema.toLearning(PanopticLabels::semanticOf(label));
  if (c < 0) c = 0;
  const std::vector<int> evaluated = schema.evaluatedClasses();
  const auto at = std::find(evaluated.begin(), evaluated.end(), c);
  return static_cast<int>(at - evaluated.begin());
}

// Brute force, point by point: (row, column) -> points, rows only for evaluated GT classes.
std::map<std::pair<int, int>, std::vector<int32_t>> cellsOf(const LabelSchema& schema,
                                                            const PanopticLabels& gt,
                                                            const PanopticLabels& pred) {
  std::map<std::pair<int, int>, std::vector<int32_t>> cells;
  const int rows = static_cast<int>(schema.evaluatedClasses().size());
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const int row = columnOfLabel(schema, gt.raw(i));
    if (row >= rows) continue;  // ignored GT class: not evaluated
    cells[{row, columnOfLabel(schema, pred.raw(i))}].push_back(static_cast<int32_t>(i));
  }
  return cells;
}

QTabWidget* tabsOf(ReviewDock* dock) { return dock->findChild<QTabWidget*>(); }

class ReviewWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    LPS_REQUIRE_DISPLAY();
    data_ = makeData(dir_);
    window_ = std::make_unique<LpsStudioWindow>(
        test::studioSchema(), StudioOptions().useSettings(false).errorDialogs(false));
    window_->resize(1600, 1000);
    window_->show();
    dock_ = window_->findChild<ReviewDock*>("ReviewDock");
    ASSERT_NE(dock_, nullptr);
    QSignalSpy shown(window_.get(), &MainWindow::scanShown);
    ASSERT_TRUE(window_->openPath(QString::fromStdString(data_.dataset)));
    ASSERT_TRUE(test::waitForScan(*window_, shown, 0));
  }

  void openReview() {
    QSignalSpy ready(dock_, &ReviewDock::reviewReady);
    dock_->openReview(ReviewOptions()
                          .datasetPath(data_.dataset)
                          .predictionsPath(data_.predictions)
                          .borderIoU(false));
    ASSERT_TRUE(ready.wait(60000));
    ASSERT_NE(dock_->session(), nullptr);
  }

  std::string frameOnScreen() const { return window_->currentScan()->entry.frame; }

  PanopticLabels read(const std::string& path) {
    auto l = readLabelFile(path);
    EXPECT_TRUE(l) << l.message();
    return l ? *l : PanopticLabels();
  }

  // Views, legend and Colour-by actions all show the review's error map of the scan on screen.
  void expectReviewColoursEverywhere() {
    ASSERT_TRUE(window_->currentScan());
    const std::string frame = frameOnScreen();
    EXPECT_EQ(window_->colourMode(), ColourMode::kReview);
    QStringList checked;
    auto* bar = window_->findChild<QToolBar*>("MainToolBar");
    ASSERT_NE(bar, nullptr);
    for (QAction* action : bar->actions()) {
      if (action->isCheckable() && action->isChecked() && !action->data().toString().isEmpty()) {
        checked << action->data().toString();
        EXPECT_FALSE(action->text().contains("Semantic")) << action->text().toStdString();
        EXPECT_FALSE(action->text().contains("needs")) << action->text().toStdString();
      }
    }
    EXPECT_EQ(checked, QStringList{"review"});

    auto expected = classifyPointErrors(read(labelPath(data_.dataset, "labels", frame)),
                                        read(labelPath(data_.predictions, "predictions", frame)),
                                        nullptr, window_->schema());
    ASSERT_TRUE(expected) << expected.message();
    auto* legend = window_->findChild<ColourLegend*>();
    ASSERT_NE(legend, nullptr);
    QStringList labels;
    for (const ColourLegend::Entry& e : legend->entries()) labels << e.label;
    EXPECT_EQ(labels, (QStringList{QString("wrong %L1").arg(expected->counts.wrong),
                                   QString("correct %L1").arg(expected->counts.correct),
                                   QString("not evaluated %L1").arg(expected->counts.ignored)}))
        << labels.join(" | ").toStdString();
    EXPECT_EQ(dock_->shownErrorMap().points, expected->points);

    const RangeImage& image = window_->currentScan()->image;
    const QImage& shown = window_->rangeView()->image();
    ASSERT_EQ(shown.width(), image.width());
    const std::vector<Rgb> colours = errorMapColours(*expected);
    int compared = 0;
    for (int pixel = 0; pixel < image.pixelCount(); pixel += 5) {
      const int32_t point = image.closestPoint(pixel);
      if (point < 0) continue;
      const QColor c = shown.pixelColor(pixel % image.width(), pixel / image.width());
      const Rgb want = colours[static_cast<std::size_t>(point)];
      ASSERT_EQ(c.rgb(), QColor(want.r, want.g, want.b).rgb()) << "pixel " << pixel;
      ++compared;
    }
    EXPECT_GT(compared, 1000);
  }

  test::TempDir dir_;
  ReviewedDataset data_;
  std::unique_ptr<MainWindow> window_;
  ReviewDock* dock_ = nullptr;
};

TEST_F(ReviewWindow, OpeningAndTableClicksSwitchTheColourModeEverywhere) {
  EXPECT_EQ(window_->colourMode(), ColourMode::kSemantic);
  openReview();
  // The scan on screen when the review opened is shown in the review's colours.
  WAIT_UNTIL(window_->colourMode() == ColourMode::kReview, 10000);
  expectReviewColoursEverywhere();

  // A click on another scan in the table opens it, in the same mode everywhere.
  QTableWidget* scans = dock_->scanTable();
  int row = -1;
  for (int r = 0; r < scans->rowCount(); ++r) {
    if (!scans->item(r, 0)->text().endsWith("000002")) continue;
    row = r;
  }
  ASSERT_GE(row, 0);
  QTest::mouseClick(scans->viewport(), Qt::LeftButton, {},
                    scans->visualItemRect(scans->item(row, 0)).center());
  WAIT_UNTIL(window_->currentScan() && frameOnScreen() == "000002", 30000);
  WAIT_UNTIL(dock_->shownErrorMapScan() == dock_->session()->find("08", "000002"), 10000);
  expectReviewColoursEverywhere();

  // Choosing Semantic classes in the tool bar turns the error map switch off, and back.
  auto* bar = window_->findChild<QToolBar*>("MainToolBar");
  QAction* semantic = nullptr;
  QAction* review = nullptr;
  for (QAction* action : bar->actions()) {
    if (action->data().toString() == "semantic") semantic = action;
    if (action->data().toString() == "review") review = action;
  }
  ASSERT_TRUE(semantic && review);
  semantic->trigger();
  EXPECT_EQ(window_->colourMode(), ColourMode::kSemantic);
  auto* error_map = dock_->findChild<QCheckBox*>("ReviewErrorMap");
  ASSERT_NE(error_map, nullptr);
  EXPECT_FALSE(error_map->isChecked());
  auto* legend = window_->findChild<ColourLegend*>();
  ASSERT_FALSE(legend->entries().empty());
  EXPECT_FALSE(legend->entries().front().label.startsWith("wrong"));
  error_map->click();
  expectReviewColoursEverywhere();
  EXPECT_TRUE(review->isChecked());
}

TEST_F(ReviewWindow, ConfusionCellsEqualABruteForceCountAndRowsSumToOne) {
  openReview();
  const LabelSchema& schema = window_->schema();
  const ReviewSession& session = *dock_->session();
  std::map<std::pair<int, int>, int64_t> all;
  std::map<std::pair<int, int>, int64_t> first_scan;
  for (const ReviewedScan& scan : session.scans()) {
    const auto cells = cellsOf(schema, read(scan.pair.gt_path), read(scan.pair.pred_path));
    for (const auto& [cell, points] : cells) all[cell] += static_cast<int64_t>(points.size());
    if (scan.pair.frame == "000000") {
      for (const auto& [cell, points] : cells)
        first_scan[cell] = static_cast<int64_t>(points.size());
    }
  }
  ConfusionHeatMap* map = dock_->confusionMap();
  const ConfusionMatrix& m = map->matrix();
  ASSERT_EQ(m.rows(), static_cast<int>(schema.evaluatedClasses().size()));
  ASSERT_EQ(m.columns(), m.rows() + 1);
  int64_t off_diagonal = 0, ignored_column = 0;
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.columns(); ++c) {
      const auto it = all.find({r, c});
      const int64_t want = it == all.end() ? 0 : it->second;
      ASSERT_EQ(m.at(r, c), want) << "cell " << r << ", " << c;
      if (r != c) off_diagonal += want;
      if (c == m.columns() - 1) ignored_column += want;
    }
  }
  EXPECT_GT(off_diagonal, 0);
  EXPECT_GT(ignored_column, 0);

  // Normalised (the default): each row's shares sum to 1 and are count / row total.
  tabsOf(dock_)->setCurrentIndex(2);
  ASSERT_TRUE(map->normalised());
  int rows_with_points = 0;
  for (int r = 0; r < m.rows(); ++r) {
    int64_t total = 0;
    for (int c = 0; c < m.columns(); ++c) total += m.at(r, c);
    if (total == 0) continue;
    ++rows_with_points;
    double sum = 0;
    for (int c = 0; c < m.columns(); ++c) {
      EXPECT_DOUBLE_EQ(map->shade(r, c), double(m.at(r, c)) / double(total));
      sum += map->shade(r, c);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "row " << r;
    // The tooltip names both classes, the count and the share of the row.
    const int c = r;
    const QString tip = map->cellToolTip(r, c);
    EXPECT_TRUE(tip.contains(QString::fromStdString(m.row_names[r]))) << tip.toStdString();
    EXPECT_TRUE(tip.contains(QString("%L1 points").arg(m.at(r, c)))) << tip.toStdString();
    EXPECT_TRUE(tip.contains(QString("%1%").arg(100.0 * m.at(r, c) / total, 0, 'f', 2)))
        << tip.toStdString();
  }
  EXPECT_GT(rows_with_points, 3);

  // Raw counts: the cells that fit show their count.
  dock_->confusionNormalised()->click();
  EXPECT_FALSE(map->normalised());
  int written = 0;
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.columns(); ++c) {
      const QString text = map->cellText(r, c);
      if (m.at(r, c) == 0) {
        EXPECT_TRUE(text.isEmpty());
      }
      if (text.isEmpty() || m.at(r, c) >= 10000) continue;
      EXPECT_EQ(text, QString::number(m.at(r, c)));
      ++written;
    }
  }
  EXPECT_GT(written, 0);

  // The scan-on-screen scope covers scan 000000 alone.
  dock_->setConfusionScope(ReviewDock::ConfusionScope::kScanOnScreen);
  const ConfusionMatrix& one = map->matrix();
  for (int r = 0; r < one.rows(); ++r) {
    for (int c = 0; c < one.columns(); ++c) {
      const auto it = first_scan.find({r, c});
      ASSERT_EQ(one.at(r, c), it == first_scan.end() ? 0 : it->second) << r << ", " << c;
    }
  }
}

TEST_F(ReviewWindow, ACellClickSelectsExactlyThePointsOfThatPair) {
  openReview();
  const LabelSchema& schema = window_->schema();
  const ReviewSession& session = *dock_->session();
  const int on_screen = session.find("08", "000000");
  const ReviewedScan& first = session.scans()[static_cast<std::size_t>(on_screen)];
  const auto cells = cellsOf(schema, read(first.pair.gt_path), read(first.pair.pred_path));
  // The off-diagonal cell with most points on the scan on screen.
  std::pair<int, int> pick{-1, -1};
  std::size_t most = 0;
  for (const auto& [cell, points] : cells) {
    if (cell.first != cell.second && points.size() > most) {
      most = points.size();
      pick = cell;
    }
  }
  ASSERT_GT(most, 0u);

  // The matrix in its own window, readable: every cell at least 26 px, the whole matrix shown.
  ConfusionHeatMap* map = dock_->confusionMap();
  QDialog* own = dock_->showConfusionWindow();
  ASSERT_NE(own, nullptr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(own));
  EXPECT_EQ(map->window(), own);
  const QRect last = map->cellRect(map->matrix().rows() - 1, map->matrix().columns() - 1);
  EXPECT_GE(last.width(), 25);
  EXPECT_TRUE(map->visibleRegion().contains(last)) << "the whole matrix is shown";
  const QRect cell = map->cellRect(pick.first, pick.second);
  QSignalSpy selected(dock_, &ReviewDock::confusionCellSelected);
  QTest::mouseClick(map, Qt::LeftButton, {}, cell.center());
  WAIT_UNTIL(selected.count() == 1, 10000);
  EXPECT_EQ(selected.first().at(0).toInt(), on_screen);
  std::vector<int32_t> got = window_->selection()->selectedPoints();
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, cells.at(pick));
  // Both views show it.
  EXPECT_FALSE(window_->rangeView()->selectedPixels().empty());
  WAIT_UNTIL(window_->cloudView()->selectedPointIds().size() == most, 10000);
  EXPECT_TRUE(dock_->confusionResult()->text().contains("08/000000"))
      << dock_->confusionResult()->text().toStdString();
  // LPS_README_SCREENSHOTS=DIR keeps pictures of the matrix and the selection for the README.
  if (const char* shots = std::getenv("LPS_README_SCREENSHOTS")) {
    own->grab().save(QString(shots) + "/review-confusion.png");
    window_->screenshot().save(QString(shots) + "/review-confusion-selection.png");
  }

  // A cell with no points on the scan on screen (predicted as unlabelled) opens the first scan
  // that has some and selects them there; the result line names the scans.
  const int ignored = map->matrix().columns() - 1;
  int row = -1;
  for (int r = 0; r < map->matrix().rows() && row < 0; ++r) {
    if (map->matrix().at(r, ignored) > 0) row = r;
  }
  ASSERT_GE(row, 0);
  ASSERT_EQ(cells.count({row, ignored}), 0u);
  const QRect other = map->cellRect(row, ignored);
  QTest::mouseClick(map, Qt::LeftButton, {}, other.center());
  WAIT_UNTIL(selected.count() == 2, 30000);
  const int target = selected.last().at(0).toInt();
  const ReviewedScan& scan = session.scans()[static_cast<std::size_t>(target)];
  EXPECT_EQ(frameOnScreen(), scan.pair.frame);
  EXPECT_NE(scan.pair.frame, "000000");
  for (int i = 0; i < target; ++i) {  // no earlier scan holds any
    EXPECT_EQ(session.scans()[static_cast<std::size_t>(i)].confusion.at(row, ignored), 0);
  }
  const auto there = cellsOf(schema, read(scan.pair.gt_path), read(scan.pair.pred_path));
  got = window_->selection()->selectedPoints();
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, there.at({row, ignored}));
  int holding = 0;
  for (const ReviewedScan& s : session.scans()) holding += s.confusion.at(row, ignored) > 0;
  const QString result = dock_->confusionResult()->text();
  EXPECT_TRUE(result.contains(QString("in %1 scan(s)").arg(holding))) << result.toStdString();
  EXPECT_TRUE(result.contains(QString("Selected %L1 points on 08/%2")
                                  .arg(there.at({row, ignored}).size())
                                  .arg(QString::fromStdString(scan.pair.frame))))
      << result.toStdString();
  // The scan it opened is shown in the review's colours too.
  EXPECT_EQ(window_->colourMode(), ColourMode::kReview);

  // Closing the window gives the matrix back to the dock's tab.
  own->close();
  WAIT_UNTIL(map->window() == window_.get() || map->window() == dock_, 10000);
}

}  // namespace
}  // namespace lps
