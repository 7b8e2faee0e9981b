#include "model/curation/CuratedSetExport.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

// A link at `link` to the file `target` finally points to, replacing an older entry.
Status linkTo(const std::string& target, const fs::path& link) {
  std::error_code ec;
  const fs::path resolved = fs::canonical(target, ec);
  if (ec) return badInput(target + ": " + ec.message());
  if (fs::is_symlink(link, ec) || fs::exists(link, ec)) fs::remove(link, ec);
  fs::create_symlink(resolved, link, ec);
  if (ec) return badInput(link.string() + ": cannot link to " + target + ": " + ec.message());
  return Status::ok();
}

void countInstances(const CuratedScan& curated, CuratedSetReport& report) {
  for (const CuratedInstance& ci : curated.instances) {
    CuratedClassCounts& c = report.classes[ci.candidate.class_name];
    if (isKept(ci.outcome)) {
      ++c.accepted;
    } else {
      ++c.rejected;
    }
    c.accepted_by_hand += ci.outcome == InstanceOutcome::kAccepted;
    c.rejected_by_hand += ci.outcome == InstanceOutcome::kRejected;
  }
}

nlohmann::json manifestJson(const CurationSession& session, const CuratedSetReport& r) {
  const PseudoLabelSet& set = session.set();
  const CurationThresholds& t = session.thresholds();
  nlohmann::json classes = nlohmann::json::object();
  for (const auto& [name, c] : r.classes) {
    classes[name] = {{"accepted", c.accepted},
                     {"rejected", c.rejected},
                     {"accepted_by_hand", c.accepted_by_hand},
                     {"rejected_by_hand", c.rejected_by_hand}};
  }
  std::error_code ec;
  const fs::path source = fs::absolute(set.root(), ec);
  return {{"generator", "lps-studio pseudo-label curation"},
          {"source_set", ec ? set.root() : source.lexically_normal().string()},
          {"source_model", set.model()},
          {"source_model_sha256", set.modelSha256()},
          {"source_dataset", set.sourceDataset()},
          {"thresholds",
           {{"min_score", t.min_score},
            {"p_limit", t.p_limit},
            {"softmax_threshold", t.softmax_threshold}}},
          {"network_output_kept", set.keepsNetworkOutput()},
          {"scans",
           {{"exported", r.scans_exported},
            {"rejected", r.rejected_scans},
            {"accepted", r.accepted_scans},
            {"edited_by_hand", r.edited_scans}}},
          {"classes", classes},
          {"points", {{"total", r.points}, {"labelled", r.points_labelled}}}};
}

}  // namespace

Result<CuratedSetReport> exportCuratedSet(const CurationSession& session, const std::string& out,
                                          const CurationExportProgress& progress,
                                          const std::atomic<bool>* cancel) {
  if (out.empty()) return badInput("curation export: no output folder");
  std::error_code ec;
  if (fs::exists(out, ec) && fs::equivalent(out, session.set().root(), ec)) {
    return badInput(out + ": is the source set; export into another folder");
  }
  const PseudoLabelSet& set = session.set();
  CuratedSetReport report;
  for (const PseudoLabelSequence& seq : set.sequences()) {
    const fs::path folder = fs::path(out) / "sequences" / seq.name;
    fs::create_directories(folder / "velodyne", ec);
    if (!ec) fs::create_directories(folder / "labels", ec);
    if (ec) return badInput(folder.string() + ": cannot create: " + ec.message());
    if (!seq.poses_path.empty()) {
      if (auto s = linkTo(seq.poses_path, folder / "poses.txt"); !s) return s.error();
    }
    if (!seq.calib_path.empty()) {
      if (auto s = linkTo(seq.calib_path, folder / "calib.txt"); !s) return s.error();
    }
  }
  for (std::size_t i = 0; i < set.scans().size(); ++i) {
    if (cancel && *cancel) return badInput("curation export: cancelled");
    const PseudoLabelScan& scan = set.scans()[i];
    const ScanDecision decision = session.scanDecision(i);
    if (decision == ScanDecision::kRejected) {
      report.rejected_scans.push_back(scan.key());
    } else {
      if (decision == ScanDecision::kAccepted) report.accepted_scans.push_back(scan.key());
      auto curated = session.preview(i);
      if (!curated) return curated.error();
      const PanopticLabels* edited = session.editedLabels(i);
      if (edited && edited->size() != curated->labels.size()) {
        return badInput(scan.key() + ": edited labels hold " + std::to_string(edited->size()) +
                        " points, the scan " + std::to_string(curated->labels.size()));
      }
      if (edited) report.edited_scans.push_back(scan.key());
      const PanopticLabels& labels = edited ? *edited : curated->labels;
      const fs::path folder = fs::path(out) / "sequences" / scan.sequence;
      if (auto s = writeLabelFile((folder / "labels" / (scan.frame + ".label")).string(), labels);
          !s) {
        return s.error();
      }
      const fs::path link = folder / "velodyne" / fs::path(scan.scan_path).filename();
      if (auto s = linkTo(scan.scan_path, link); !s) return s.error();
      countInstances(*curated, report);
      ++report.scans_exported;
      report.points += static_cast<int64_t>(labels.size());
      for (uint32_t v : labels.values()) report.points_labelled += v != 0;
    }
    if (progress) progress(i + 1, set.scans().size());
  }
  report.manifest_path = (fs::path(out) / "manifest.json").string();
  const std::string text = manifestJson(session, report).dump(2) + "\n";
  if (auto s = writeFileAtomically(report.manifest_path, text.data(), text.size()); !s) {
    return s.error();
  }
  return report;
}

}  // namespace lps
