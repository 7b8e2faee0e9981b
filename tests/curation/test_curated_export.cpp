// A scripted accept/reject session exports the expected labels (point by point, against the
// independent computation) and manifest, in a layout SemanticKittiDataset (and so
// `lps train --pseudo`) reads.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "model/curation/CuratedSetExport.h"
#include "model/io/AtomicFile.h"
#include "model/io/SemanticKittiDataset.h"
#include "tests/curation/ExpectedCuration.h"

namespace lps {
namespace {

namespace fs = std::filesystem;

TEST(CuratedSetExport, ScriptedSessionExportsExpectedLabelsAndManifest) {
  test::TempDir dir;
  const std::string source = dir.file("pseudo");
  test::writeHandMadeSet(source);
  auto set = PseudoLabelSet::open(source);
  ASSERT_TRUE(set) << set.message();
  CurationSession session(std::move(set.value()));
  const CurationThresholds t = CurationThresholds().pLimit(40).softmaxThreshold(0.3).minScore(0.6);
  session.setThresholds(t);
  // Scan 0: the person (30 points) accepted, car 3 rejected; scan 0 marked accepted.
  session.setInstanceDecision(0, 2, InstanceDecision::kAccept);
  session.setInstanceDecision(0, 3, InstanceDecision::kReject);
  session.setScanDecision(0, ScanDecision::kAccepted);
  // Scan 1: edited by hand (every point road) after rejecting all its instances.
  session.setAllInstances(1, InstanceDecision::kReject);
  session.setEditedLabels(1, PanopticLabels(test::kHandMadePoints, 40u));
  // Scan 2: rejected as a whole.
  session.setScanDecision(2, ScanDecision::kRejected);
  // A decision set back to auto is forgotten.
  session.setInstanceDecision(0, 1, InstanceDecision::kReject);
  session.setInstanceDecision(0, 1, InstanceDecision::kAuto);

  const std::string out = dir.file("curated");
  auto report = exportCuratedSet(session, out);
  ASSERT_TRUE(report) << report.message();

  const std::map<uint32_t, InstanceDecision> scan0 = {{2, InstanceDecision::kAccept},
                                                      {3, InstanceDecision::kReject}};
  const PanopticLabels expected0 = test::expectedCuratedLabels(0, t, scan0);
  auto labels0 = readLabelFile(out + "/sequences/08/labels/000000.label");
  ASSERT_TRUE(labels0) << labels0.message();
  ASSERT_EQ(labels0->size(), expected0.size());
  for (std::size_t i = 0; i < expected0.size(); ++i) {
    ASSERT_EQ(labels0->raw(i), expected0.raw(i)) << "point " << i;
  }
  EXPECT_EQ(*readLabelFile(out + "/sequences/08/labels/000001.label"),
            PanopticLabels(test::kHandMadePoints, 40u));
  EXPECT_FALSE(fs::exists(out + "/sequences/08/labels/000002.label"));
  EXPECT_FALSE(fs::exists(out + "/sequences/08/velodyne/000002.bin"));
  EXPECT_TRUE(
      fs::equivalent(out + "/sequences/08/velodyne/000000.bin", source + "/source/000000.bin"));
  EXPECT_TRUE(fs::equivalent(out + "/sequences/08/poses.txt", source + "/source/poses.txt"));

  // What `lps train --pseudo` opens: two labelled scans.
  auto dataset = SemanticKittiDataset::open(out, {});
  ASSERT_TRUE(dataset) << dataset.message();
  ASSERT_EQ(dataset->scanCount(), 2u);
  for (const ScanEntry& e : dataset->sequences()[0].scans) EXPECT_TRUE(e.has_labels);

  auto text = readWholeFile(out + "/manifest.json");
  ASSERT_TRUE(text);
  const nlohmann::json m = nlohmann::json::parse(*text);
  EXPECT_EQ(m["source_set"], fs::absolute(source).lexically_normal().string());
  EXPECT_EQ(m["source_model_sha256"], "abc");
  EXPECT_EQ(m["thresholds"]["p_limit"], 40);
  EXPECT_EQ(m["thresholds"]["softmax_threshold"], 0.3);
  EXPECT_EQ(m["thresholds"]["min_score"], 0.6);
  EXPECT_EQ(m["scans"]["exported"], 2);
  EXPECT_EQ(m["scans"]["rejected"], nlohmann::json::array({"08/000002"}));
  EXPECT_EQ(m["scans"]["accepted"], nlohmann::json::array({"08/000000"}));
  EXPECT_EQ(m["scans"]["edited_by_hand"], nlohmann::json::array({"08/000001"}));

  // Per class over the exported scans 0 and 1, worked out from the instance list.
  std::map<std::string, std::array<int64_t, 4>> expected;  // accepted, rejected, by hand a/r
  for (int scan : {0, 1}) {
    for (const auto& inst : test::handMadeInstances(scan)) {
      auto& c = expected[inst.name];
      const auto& d = scan == 0 ? scan0 : std::map<uint32_t, InstanceDecision>{};
      InstanceDecision decision = InstanceDecision::kAuto;
      if (scan == 1) decision = InstanceDecision::kReject;
      if (d.count(inst.id)) decision = d.at(inst.id);
      std::size_t survivors = 0;
      const auto conf = test::handMadeConfidence(scan);
      for (std::size_t i = inst.first; i < inst.first + inst.count; ++i)
        survivors += conf[i] >= 0.3f;
      const bool kept =
          decision == InstanceDecision::kAccept ||
          (decision == InstanceDecision::kAuto && inst.score >= 0.6 && survivors >= 40);
      ++c[kept ? 0 : 1];
      c[2] += decision == InstanceDecision::kAccept;
      c[3] += decision == InstanceDecision::kReject;
    }
  }
  ASSERT_EQ(m["classes"].size(), expected.size());
  for (const auto& [name, c] : expected) {
    EXPECT_EQ(m["classes"][name]["accepted"], c[0]) << name;
    EXPECT_EQ(m["classes"][name]["rejected"], c[1]) << name;
    EXPECT_EQ(m["classes"][name]["accepted_by_hand"], c[2]) << name;
    EXPECT_EQ(m["classes"][name]["rejected_by_hand"], c[3]) << name;
  }
  int64_t labelled = 0;
  for (uint32_t v : expected0.values()) labelled += v != 0;
  EXPECT_EQ(m["points"]["labelled"], labelled + static_cast<int64_t>(test::kHandMadePoints));

  // Exporting again after accepting scan 2 brings it back; into the source it refuses.
  session.setScanDecision(2, ScanDecision::kPending);
  ASSERT_TRUE(exportCuratedSet(session, out));
  EXPECT_TRUE(fs::exists(out + "/sequences/08/labels/000002.label"));
  EXPECT_FALSE(exportCuratedSet(session, source));
}

TEST(CuratedSetExport, EditedLabelsOfTheWrongSizeAreAnError) {
  test::TempDir dir;
  test::writeHandMadeSet(dir.file("pseudo"));
  auto set = PseudoLabelSet::open(dir.file("pseudo"));
  ASSERT_TRUE(set);
  CurationSession session(std::move(set.value()));
  session.setEditedLabels(0, PanopticLabels(5));
  auto report = exportCuratedSet(session, dir.file("curated"));
  ASSERT_FALSE(report);
  EXPECT_NE(report.message().find("08/000000"), std::string::npos) << report.message();
  EXPECT_FALSE(fs::exists(dir.file("curated") + "/manifest.json"));
}

}  // namespace
}  // namespace lps
