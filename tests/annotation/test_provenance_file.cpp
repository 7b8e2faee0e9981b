// The provenance sidecar: what annotators did survives a save and reopen, and a sidecar that no
// longer describes the label file (changed by another tool, damaged) is refused with a note
// instead of being applied to the wrong points.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/annotation/AnnotationDocument.h"
#include "model/annotation/JournalChecksum.h"
#include "model/annotation/ProvenanceFile.h"
#include "model/io/AtomicFile.h"
#include "model/io/LabelFile.h"
#include "tests/annotation/AnnotationFixtures.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

namespace fs = std::filesystem;
using test::L;
using test::TwentyPointScan;

struct EditedScan : test::TwentyPointScanOnDisk {
  std::vector<Provenance> saved;

  // Opens the twenty-point scan as network labels, accepts a prediction for two points, paints
  // two by hand, saves.
  EditedScan() {
    auto doc = open(Provenance::kPredicted);
    EXPECT_TRUE(doc->adoptLabels({4, 5}, {L(48, 0), L(48, 0)}, Provenance::kPseudo, "accept"));
    EXPECT_TRUE(doc->assignClass({0, 19}, 72));
    EXPECT_TRUE(doc->save());
    saved = doc->provenance();
  }
  Result<AnnotationDocument> open(Provenance loaded_as) const {
    return AnnotationDocument::open(scan_path, label_path, test::kittiSchema(), loaded_as);
  }
};

TEST(ProvenanceFile, SavedProvenanceComesBackOnReopen) {
  EditedScan scan;
  ASSERT_EQ(scan.saved[0], Provenance::kManual);
  ASSERT_EQ(scan.saved[4], Provenance::kPseudo);
  ASSERT_EQ(scan.saved[1], Provenance::kPredicted);
  // Layout: magic, count, checksum, one byte per point.
  const auto bytes = readWholeFile(provenancePathFor(scan.label_path));
  ASSERT_TRUE(bytes) << bytes.message();
  ASSERT_EQ(bytes->size(), 8u + 8u + 8u + 20u);
  EXPECT_EQ(bytes->substr(0, 8), "LPSPROV1");
  EXPECT_EQ(static_cast<uint8_t>((*bytes)[8]), 20u);
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(static_cast<uint8_t>((*bytes)[24 + i]), static_cast<uint8_t>(scan.saved[i]));
  }
  EXPECT_EQ(provenancePathFor(scan.label_path), scan.dir.file("labels/.000000.label.provenance"));

  // Reopened as anything, the points keep where their labels came from.
  auto reopened = scan.open(Provenance::kManual);
  ASSERT_TRUE(reopened) << reopened.message();
  EXPECT_EQ(reopened->provenance(), scan.saved);
  EXPECT_EQ(reopened->provenanceNote(), "");
}

TEST(ProvenanceFile, ALabelFileChangedElsewhereIgnoresTheSidecar) {
  EditedScan scan;
  auto labels = readLabelFile(scan.label_path);
  ASSERT_TRUE(labels);
  labels->values()[7] = L(50, 0);  // another tool relabels one point
  ASSERT_TRUE(writeLabelFile(scan.label_path, *labels));
  auto reopened = scan.open(Provenance::kPredicted);
  ASSERT_TRUE(reopened) << reopened.message();
  EXPECT_NE(reopened->provenanceNote().find("other labels"), std::string::npos)
      << reopened->provenanceNote();
  for (std::size_t i = 0; i < 20; ++i) {
    const Provenance expected =
        labels->semantic(i) == 0 ? Provenance::kUnlabelled : Provenance::kPredicted;
    EXPECT_EQ(reopened->provenance()[i], expected) << "point " << i;
  }
}

TEST(ProvenanceFile, DamagedSidecarsAreRefusedWithTheirReason) {
  EditedScan scan;
  const std::string path = provenancePathFor(scan.label_path);
  const std::string good = *readWholeFile(path);
  auto noteAfterWriting = [&](const std::string& bytes) {
    EXPECT_TRUE(writeFileAtomically(path, bytes.data(), bytes.size()));
    auto doc = scan.open(Provenance::kManual);
    EXPECT_TRUE(doc) << doc.message();
    EXPECT_EQ(doc->provenance()[4], Provenance::kManual);  // not the saved "pseudo"
    return doc ? doc->provenanceNote() : std::string();
  };
  EXPECT_NE(noteAfterWriting(good.substr(0, 30)).find("holds 6 of 20"), std::string::npos);
  EXPECT_NE(noteAfterWriting("LPSJRNL1" + good.substr(8)).find("bad header"), std::string::npos);
  std::string unknown = good;
  unknown[24 + 3] = 9;
  EXPECT_NE(noteAfterWriting(unknown).find("unknown provenance 9 at point 3"), std::string::npos);
  EXPECT_NE(noteAfterWriting("").find("bad header"), std::string::npos);
}

TEST(ProvenanceFile, GroundTruthIsTheDefaultAndOldSidecarsStillRead) {
  test::TwentyPointScanOnDisk data;
  // No sidecar: the dataset's labels are ground truth, not "manual".
  auto fresh = AnnotationDocument::open(data.scan_path, data.label_path, test::kittiSchema());
  ASSERT_TRUE(fresh) << fresh.message();
  EXPECT_EQ(fresh->provenance()[0], Provenance::kGroundTruth);
  EXPECT_EQ(fresh->provenance()[18], Provenance::kUnlabelled);
  EXPECT_STREQ(provenanceName(Provenance::kGroundTruth), "ground truth");

  // A sidecar as written before "ground truth" existed (values 0-3 only), built byte by byte.
  const PanopticLabels labels(TwentyPointScan::labels());
  std::string old_bytes = "LPSPROV1";
  auto put64 = [&](uint64_t v) { old_bytes.append(reinterpret_cast<const char*>(&v), 8); };
  put64(20);
  put64(labelsChecksum(labels));
  for (int i = 0; i < 20; ++i) old_bytes.push_back(static_cast<char>(i < 18 ? i % 4 : 0));
  const std::string path = provenancePathFor(data.label_path);
  ASSERT_TRUE(writeFileAtomically(path, old_bytes.data(), old_bytes.size()));
  auto old_read = readProvenanceFile(data.label_path, labels);
  ASSERT_TRUE(old_read) << old_read.message();
  ASSERT_EQ(old_read->size(), 20u);
  for (int i = 0; i < 18; ++i) EXPECT_EQ(static_cast<int>((*old_read)[i]), i % 4) << i;

  // The new value round-trips through the sidecar.
  std::vector<Provenance> with_truth(20, Provenance::kGroundTruth);
  with_truth[18] = with_truth[19] = Provenance::kUnlabelled;
  ASSERT_TRUE(writeProvenanceFile(data.label_path, labels, with_truth));
  auto read = readProvenanceFile(data.label_path, labels);
  ASSERT_TRUE(read) << read.message();
  EXPECT_EQ(*read, with_truth);
}

TEST(ProvenanceFile, ASidecarThatCannotBeWrittenFailsTheSaveAndLosesNothing) {
  EditedScan scan;
  const std::string path = provenancePathFor(scan.label_path);
  fs::remove(path);
  fs::create_directories(path + "/blocked");  // a folder where the sidecar goes
  auto doc = scan.open(Provenance::kManual);
  ASSERT_TRUE(doc);
  const PanopticLabels before = doc->labels();
  ASSERT_TRUE(doc->assignClass({2}, 81));
  ASSERT_TRUE(doc->isDirty());
  const Status saved = doc->save();
  ASSERT_FALSE(saved);
  EXPECT_NE(saved.message().find("cannot save " + scan.label_path), std::string::npos)
      << saved.message();
  EXPECT_TRUE(doc->isDirty());
  EXPECT_EQ(readLabelFile(scan.label_path)->values(), before.values());
}

}  // namespace
}  // namespace lps
