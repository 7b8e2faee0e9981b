#include "model/review/ReviewCsv.h"

#include <filesystem>
#include <sstream>

#include "model/io/AtomicFile.h"

namespace lps {
namespace {

std::ostringstream precise() {
  std::ostringstream s;
  s.precision(17);
  return s;
}

void scoreCells(std::ostringstream& s, const ScanScore& v) {
  s << "," << v.pq << "," << v.pq_things << "," << v.pq_stuff << "," << v.miou << ","
    << v.worst_class_name << "," << v.worst_class_pq;
}

// Border IoU of a thing class, empty when the review has none.
std::string borderCell(const ReviewedModel& model, int learning_id) {
  if (!model.border) return "";
  for (const BorderClassIoU& b : model.border->classes) {
    if (b.learning_id == learning_id) {
      std::ostringstream s = precise();
      s << b.iou;
      return s.str();
    }
  }
  return "";
}

}  // namespace

std::string reviewScanTable(const ReviewSession& session) {
  std::ostringstream s = precise();
  s << "sequence,frame,pq,pq_things,pq_stuff,miou,worst_class,worst_class_pq";
  if (session.hasBaseline()) {
    s << ",baseline_pq,baseline_pq_things,baseline_pq_stuff,baseline_miou,baseline_worst_class,"
         "baseline_worst_class_pq,pq_gain";
  }
  s << "\n";
  for (const ReviewedScan& scan : session.scans()) {
    s << scan.pair.sequence << "," << scan.pair.frame;
    scoreCells(s, scan.score);
    if (scan.baseline_score) {
      scoreCells(s, *scan.baseline_score);
      s << "," << scan.score.pq - scan.baseline_score->pq;
    }
    s << "\n";
  }
  return s.str();
}

std::string reviewClassTable(const ReviewSession& session) {
  std::ostringstream s = precise();
  s << "model,class,thing,pq,sq,rq,iou,tp,fp,fn,border_iou\n";
  auto rows = [&](const std::string& name, const ReviewedModel& model) {
    for (const ClassScores& c : model.scores.classes) {
      s << name << "," << c.name << "," << (c.thing ? 1 : 0) << "," << c.pq << "," << c.sq << ","
        << c.rq << "," << c.iou << "," << c.tp << "," << c.fp << "," << c.fn << ","
        << (c.thing ? borderCell(model, c.learning_id) : "") << "\n";
    }
    const PanopticScores& m = model.scores;
    s << name << ",mean,," << m.pq << "," << m.sq << "," << m.rq << "," << m.miou << ",,,,";
    if (model.border) s << model.border->mean_iou;
    s << "\n";
  };
  rows("prediction", session.prediction());
  if (session.baseline()) rows("baseline", *session.baseline());
  return s.str();
}

std::string reviewConfusionTable(const ReviewSession& session) {
  const std::vector<ClassScores>& classes = session.prediction().scores.classes;
  const std::vector<int64_t>& confusion = session.prediction().scores.confusion;
  const std::size_t k = classes.size();
  std::ostringstream s;
  s << "prediction\\ground_truth";
  for (const ClassScores& c : classes) s << "," << c.name;
  s << "\n";
  for (std::size_t p = 0; p < k; ++p) {
    s << classes[p].name;
    for (std::size_t g = 0; g < k; ++g) s << "," << confusion[p * k + g];
    s << "\n";
  }
  return s.str();
}

std::vector<std::string> reviewCsvPaths(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path stem = p.parent_path() / p.stem();
  return {path, stem.string() + "_classes.csv", stem.string() + "_confusion.csv"};
}

Status writeReviewCsv(const ReviewSession& session, const std::string& path) {
  const std::vector<std::string> paths = reviewCsvPaths(path);
  const std::string tables[] = {reviewScanTable(session), reviewClassTable(session),
                                reviewConfusionTable(session)};
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Status written = writeFileAtomically(paths[i], tables[i].data(), tables[i].size());
    if (!written) return written;
  }
  return Status::ok();
}

}  // namespace lps
