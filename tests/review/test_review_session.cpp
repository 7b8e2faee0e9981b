// The review's figures equal `lps eval` on the same data (the built binary, --json and
// --per-scan), for the prediction and the baseline; its CSV reads back the same numbers.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "model/io/ResourcePaths.h"
#include "model/review/ReviewCsv.h"
#include "model/review/ReviewSession.h"
#include "tests/review/ReviewTestData.h"
#include "tests/support/CsvFile.h"

namespace lps {
namespace {

LabelSchema schema() { return *LabelSchema::load(defaultSchemaPath()); }

using test::readCsv;

struct EvalOutput {
  nlohmann::json json;
  std::map<std::string, std::vector<std::string>> per_scan;  // "08/000001" -> CSV row
};

EvalOutput runEval(const test::TempDir& dir, const std::string& dataset,
                   const std::string& predictions) {
  const std::string csv = dir.file("per_scan.csv");
  const test::CommandResult r =
      test::runCommand(test::lpsBinary() + " eval --dataset " + dataset + " --predictions " +
                       predictions + " --json --border-iou --per-scan " + csv);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EvalOutput out;
  out.json = nlohmann::json::parse(r.out);
  const auto rows = readCsv(csv);
  for (std::size_t i = 1; i < rows.size(); ++i)
    out.per_scan[rows[i][0] + "/" + rows[i][1]] = rows[i];
  return out;
}

void expectSameAsEval(const ReviewedModel& model, const std::vector<ReviewedScan>& scans,
                      bool baseline, const EvalOutput& eval) {
  const PanopticScores& s = model.scores;
  const nlohmann::json& j = eval.json;
  EXPECT_EQ(s.pq, j["pq_mean"].get<double>());
  EXPECT_EQ(s.pq_dagger, j["pq_dagger"].get<double>());
  EXPECT_EQ(s.sq, j["sq_mean"].get<double>());
  EXPECT_EQ(s.rq, j["rq_mean"].get<double>());
  EXPECT_EQ(s.miou, j["iou_mean"].get<double>());
  EXPECT_EQ(s.pq_things, j["pq_things"].get<double>());
  EXPECT_EQ(s.pq_stuff, j["pq_stuff"].get<double>());
  EXPECT_EQ(s.scans, j["scans"].get<int64_t>());
  for (const ClassScores& c : s.classes) {
    const nlohmann::json& jc = j["classes"][c.name];
    EXPECT_EQ(c.pq, jc["pq"].get<double>()) << c.name;
    EXPECT_EQ(c.iou, jc["iou"].get<double>()) << c.name;
    EXPECT_EQ(c.tp, jc["tp"].get<int64_t>()) << c.name;
    EXPECT_EQ(c.fp, jc["fp"].get<int64_t>()) << c.name;
    EXPECT_EQ(c.fn, jc["fn"].get<int64_t>()) << c.name;
  }
  ASSERT_TRUE(model.border.has_value());
  EXPECT_EQ(model.border->mean_iou, j["border_iou"]["mean"].get<double>());
  for (const BorderClassIoU& b : model.border->classes) {
    EXPECT_EQ(b.iou, j["border_iou"][b.name].get<double>()) << b.name;
  }
  ASSERT_EQ(eval.per_scan.size(), scans.size());
  for (const ReviewedScan& scan : scans) {
    const ScanScore& v = baseline ? *scan.baseline_score : scan.score;
    const auto& row = eval.per_scan.at(scan.pair.sequence + "/" + scan.pair.frame);
    // sequence,frame,pq,miou,pq_things,pq_stuff,worst_class,worst_class_pq
    EXPECT_EQ(v.pq, std::stod(row[2]));
    EXPECT_EQ(v.miou, std::stod(row[3]));
    EXPECT_EQ(v.pq_things, std::stod(row[4]));
    EXPECT_EQ(v.pq_stuff, std::stod(row[5]));
    EXPECT_EQ(v.worst_class_name, row[6]);
    EXPECT_EQ(v.worst_class_pq, std::stod(row[7]));
  }
}

TEST(ReviewSession, FiguresEqualLpsEvalForPredictionAndBaseline) {
  test::TempDir dir;
  const test::ReviewData data = test::makeReviewData(dir);
  auto session = ReviewSession::open(ReviewOptions()
                                         .datasetPath(data.dataset)
                                         .predictionsPath(data.predictions)
                                         .baselinePath(data.baseline),
                                     schema());
  ASSERT_TRUE(session) << session.message();
  ASSERT_EQ(session->scans().size(), 3u);
  ASSERT_TRUE(session->hasBaseline());
  // Neither model is perfect, and they differ.
  EXPECT_LT(session->prediction().scores.pq, 1.0);
  EXPECT_GT(session->prediction().scores.pq, 0.0);
  EXPECT_NE(session->prediction().scores.pq, session->baseline()->scores.pq);

  expectSameAsEval(session->prediction(), session->scans(), false,
                   runEval(dir, data.dataset, data.predictions));
  expectSameAsEval(*session->baseline(), session->scans(), true,
                   runEval(dir, data.dataset, data.baseline));
}

TEST(ReviewSession, ConfusionMatrixEqualsAPointByPointCount) {
  test::TempDir dir;
  const test::ReviewData data = test::makeReviewData(dir, 2);
  const LabelSchema s = schema();
  auto session = ReviewSession::open(
      ReviewOptions().datasetPath(data.dataset).predictionsPath(data.predictions).borderIoU(false),
      s);
  ASSERT_TRUE(session) << session.message();
  EXPECT_FALSE(session->prediction().border.has_value());
  const auto& classes = session->prediction().scores.classes;
  const std::size_t k = classes.size();
  std::map<int, std::size_t> column;
  for (std::size_t c = 0; c < k; ++c) column[classes[c].learning_id] = c;
  std::vector<int64_t> expected(k * k, 0);
  for (const ReviewedScan& scan : session->scans()) {
    auto gt = readLabelFile(scan.pair.gt_path);
    auto pred = readLabelFile(scan.pair.pred_path);
    ASSERT_TRUE(gt && pred);
    for (std::size_t i = 0; i < gt->size(); ++i) {
      const auto g = column.find(s.toLearning(gt->semantic(i)));
      const auto p = column.find(s.toLearning(pred->semantic(i)));
      if (g == column.end() || p == column.end()) continue;
      ++expected[p->second * k + g->second];
    }
  }
  EXPECT_EQ(session->prediction().scores.confusion, expected);
}

TEST(ReviewCsv, ScanTableReadsBackTheSessionFigures) {
  test::TempDir dir;
  const test::ReviewData data = test::makeReviewData(dir, 2);
  auto session = ReviewSession::open(ReviewOptions()
                                         .datasetPath(data.dataset)
                                         .predictionsPath(data.predictions)
                                         .baselinePath(data.baseline),
                                     schema());
  ASSERT_TRUE(session) << session.message();
  const std::string path = dir.file("review.csv");
  ASSERT_TRUE(writeReviewCsv(*session, path));
  const auto rows = readCsv(path);
  ASSERT_EQ(rows.size(), session->scans().size() + 1);
  EXPECT_EQ(rows[0][2], "pq");
  EXPECT_EQ(rows[0].back(), "pq_gain");
  for (std::size_t i = 0; i < session->scans().size(); ++i) {
    const ReviewedScan& scan = session->scans()[i];
    EXPECT_EQ(rows[i + 1][1], scan.pair.frame);
    EXPECT_EQ(std::stod(rows[i + 1][2]), scan.score.pq);
    EXPECT_EQ(std::stod(rows[i + 1][8]), scan.baseline_score->pq);
    EXPECT_EQ(std::stod(rows[i + 1].back()), scan.score.pq - scan.baseline_score->pq);
  }
  const auto classes = readCsv(reviewCsvPaths(path)[1]);
  const auto& first = session->prediction().scores.classes.front();
  EXPECT_EQ(classes[1][1], first.name);
  EXPECT_EQ(std::stod(classes[1][3]), first.pq);
  const auto confusion = readCsv(reviewCsvPaths(path)[2]);
  const std::size_t k = session->prediction().scores.classes.size();
  ASSERT_EQ(confusion.size(), k + 1);
  EXPECT_EQ(std::stoll(confusion[1][1]), session->prediction().scores.confusion[0]);
}

TEST(ReviewSession, ReportsAMissingPredictionFileAndAWrongLabelCount) {
  test::TempDir dir;
  const test::ReviewData data = test::makeReviewData(dir, 2);
  namespace fs = std::filesystem;
  const fs::path pred = fs::path(data.baseline) / "sequences" / "08" / "predictions";
  fs::remove(pred / "000001.label");
  auto missing = ReviewSession::open(
      ReviewOptions().datasetPath(data.dataset).predictionsPath(data.baseline), schema());
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.message().find("000001"), std::string::npos) << missing.message();
  ASSERT_TRUE(writeLabelFile((pred / "000001.label").string(), PanopticLabels(5, 40u)));
  auto short_file = ReviewSession::open(
      ReviewOptions().datasetPath(data.dataset).predictionsPath(data.baseline), schema());
  ASSERT_FALSE(short_file);
  EXPECT_NE(short_file.message().find("000001.label"), std::string::npos) << short_file.message();
}

}  // namespace
}  // namespace lps
