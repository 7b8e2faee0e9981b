// The window's pieces on their own: range-image view geometry, recent datasets in QSettings,
// the loader's cache bound, and the lps-studio --screenshot command.

#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <filesystem>

#include "tests/support/TestData.h"
#include "tests/widgets/StudioTestSupport.h"
#include "widgets/loading/ScanLoader.h"
#include "widgets/rangeview/RangeImageView.h"
#include "widgets/studio/RecentDatasets.h"

namespace lps {
namespace {

TEST(RangeImageView, PixelUnderTheMouseFollowsStretchZoomAndPan) {
  LPS_REQUIRE_DISPLAY();
  RangeImageView view;
  view.resize(1000, 300);
  view.setImage(std::vector<Rgb>(4 * 10), 4, 10);  // 10 columns of 100 screen pixels
  view.setRowStretch(5);
  EXPECT_EQ(view.pixelAt(QPointF(0.5, 0.5)), 0);
  EXPECT_EQ(view.pixelAt(QPointF(350, 12)), 2 * 10 + 3);  // row 12/5 = 2, column 350/100 = 3
  EXPECT_EQ(view.pixelAt(QPointF(350, 20.5)), -1);        // below the 4 rows
  EXPECT_EQ(view.pixelCentre(2 * 10 + 3), QPointF(350, 12.5));
  // Zoom 2 around (100, 0): column 1 starts at 100 still, and is 200 pixels wide.
  view.setZoom(2.0, QPointF(100, 0));
  EXPECT_EQ(view.pixelAt(QPointF(101, 1)), 1);
  EXPECT_EQ(view.pixelAt(QPointF(299, 1)), 1);
  EXPECT_EQ(view.pixelAt(QPointF(301, 1)), 2);
  EXPECT_EQ(view.pixelAt(QPointF(301, 10.5)), 10 + 2);  // rows are 10 pixels tall now
  view.resetView();
  EXPECT_EQ(view.pixelAt(QPointF(350, 12)), 2 * 10 + 3);
}

TEST(RecentDatasets, NewestFirstBoundedAndKeptInSettings) {
  test::TempDir dir;
  QSettings settings(QString::fromStdString(dir.file("studio.ini")), QSettings::IniFormat);
  RecentDatasets recent(3);
  for (const char* path : {"/a", "/b", "/c", "/b", "/d"}) recent.add(path);
  EXPECT_EQ(recent.paths(), QStringList({"/d", "/b", "/c"}));
  recent.save(settings);
  settings.sync();
  QSettings reread(QString::fromStdString(dir.file("studio.ini")), QSettings::IniFormat);
  RecentDatasets restored(3);
  restored.load(reread);
  EXPECT_EQ(restored.paths(), recent.paths());
}

TEST(ScanLoader, LoadsOffTheUiThreadAndKeepsTheCacheBounded) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  Result<SemanticKittiDataset> dataset =
      SemanticKittiDataset::open(test::sharedData("semantickitti"));
  ASSERT_TRUE(dataset.isOk());
  ScanLoader loader(2);
  loader.setEntries(dataset->allScans());
  QSignalSpy ready(&loader, &ScanLoader::scanReady);
  loader.request(0);
  EXPECT_EQ(ready.count(), 0);  // not synchronous: it loads on the worker
  EXPECT_TRUE(loader.isLoading());
  ASSERT_TRUE(ready.wait(30000));
  EXPECT_EQ(ready.front().at(0).toInt(), 0);
  loader.prefetch(1);
  loader.prefetch(2);
  QSignalSpy idle(&loader, &ScanLoader::idle);
  while (loader.isLoading()) ASSERT_TRUE(idle.wait(30000));
  EXPECT_EQ(loader.cache().size(), 2u);  // three decoded, two kept
  EXPECT_FALSE(loader.isCached(0));
  EXPECT_TRUE(loader.isCached(2));
  ready.clear();
  loader.request(2);  // cached: answered at once
  ASSERT_EQ(ready.count(), 1);
  EXPECT_EQ(ready.front().at(1).value<ViewedScanPtr>()->pointCount(), 124478u);
}

TEST(StudioCommand, ScreenshotWritesAPngOfTheWindow) {
  LPS_REQUIRE_DISPLAY();
  LPS_REQUIRE_SHARED_DATA();
  const QString binary = QString::fromStdString(test::binaryPath("app/lps-studio"));
  if (!QFile::exists(binary)) GTEST_SKIP() << "lps-studio not built";
  test::TempDir dir;
  const QString out = QString::fromStdString(dir.file("shot.png"));
  QProcess studio;
  studio.start(binary, {"--screenshot", out, "--mode", "semantic", "--size", "900x600",
                        QString::fromStdString(test::sharedData("semantickitti"))});
  ASSERT_TRUE(studio.waitForFinished(120000));
  EXPECT_EQ(studio.exitCode(), 0) << studio.readAllStandardError().toStdString();
  const QImage image(out);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), QSize(900, 600));

  QProcess bad;
  bad.start(binary, {"--screenshot", out, "--mode", "rainbow",
                     QString::fromStdString(test::sharedData("semantickitti"))});
  ASSERT_TRUE(bad.waitForFinished(60000));
  EXPECT_EQ(bad.exitCode(), 2);
  EXPECT_TRUE(bad.readAllStandardError().contains("rainbow"));

  QProcess help;
  help.start(binary, {"--help"});
  ASSERT_TRUE(help.waitForFinished(60000));
  EXPECT_EQ(help.exitCode(), 0);
  EXPECT_TRUE(help.readAllStandardOutput().contains("--screenshot FILE"));

  QProcess missing;
  missing.start(binary, {"--screenshot", out, QString::fromStdString(dir.file("nowhere"))});
  ASSERT_TRUE(missing.waitForFinished(60000));
  EXPECT_EQ(missing.exitCode(), 2);
  EXPECT_TRUE(missing.readAllStandardError().contains("nowhere"));
}

}  // namespace
}  // namespace lps
