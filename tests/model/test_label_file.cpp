#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "model/io/LabelFile.h"
#include "tests/support/ScanFiles.h"
#include "tests/support/TestData.h"

namespace lps {
namespace {

PanopticLabels someLabels(std::size_t n) {
  PanopticLabels labels(n);
  for (std::size_t i = 0; i < n; ++i) labels.set(i, static_cast<uint32_t>(i % 300), i % 7);
  return labels;
}

TEST(LabelFile, ComposesSemanticAndInstance) {
  PanopticLabels l(1);
  l.set(0, 252, 3);
  EXPECT_EQ(l.raw(0), 252u | (3u << 16));
  EXPECT_EQ(l.semantic(0), 252u);
  EXPECT_EQ(l.instance(0), 3u);
}

TEST(LabelFile, RealLabelRoundTripIsByteIdentical) {
  LPS_REQUIRE_SHARED_DATA();
  const std::string src = test::sharedData("semantickitti/sequences/00/labels/000000.label");
  auto labels = readLabelFile(src, 124668);
  ASSERT_TRUE(labels) << labels.message();
  test::TempDir dir;
  ASSERT_TRUE(writeLabelFile(dir.file("000000.label"), *labels));
  EXPECT_EQ(test::readWholeFileForTest(dir.file("000000.label")), test::readWholeFileForTest(src));
}

TEST(LabelFile, CountMismatchAndTruncationAreErrors) {
  test::TempDir dir;
  ASSERT_TRUE(writeLabelFile(dir.file("a.label"), someLabels(10)));
  auto mismatch = readLabelFile(dir.file("a.label"), 11);
  ASSERT_FALSE(mismatch);
  EXPECT_NE(mismatch.message().find("holds 10 labels but the scan has 11 points"),
            std::string::npos);
  test::writeRawFile(dir.file("b.label"), "abcdefg", 7);
  auto truncated = readLabelFile(dir.file("b.label"));
  ASSERT_FALSE(truncated);
  EXPECT_NE(truncated.message().find("multiple of 4"), std::string::npos);
}

// An empty file once reached memcpy with a null pointer (UBSan, libFuzzer run of issue 21).
TEST(LabelFile, AnEmptyFileHoldsNoLabels) {
  test::TempDir dir;
  test::writeRawFile(dir.file("empty.label"), "", 0);
  auto any = readLabelFile(dir.file("empty.label"));
  ASSERT_TRUE(any) << any.message();
  EXPECT_EQ(any->size(), 0u);
  auto counted = readLabelFile(dir.file("empty.label"), 5);
  ASSERT_FALSE(counted);
  EXPECT_NE(counted.message().find("holds 0 labels but the scan has 5 points"), std::string::npos)
      << counted.message();
}

TEST(LabelFile, KeepsABackupWhenAsked) {
  test::TempDir dir;
  const std::string path = dir.file("x.label");
  ASSERT_TRUE(writeLabelFile(path, someLabels(5)));
  ASSERT_TRUE(writeLabelFile(path, someLabels(8), AtomicWriteOptions().keepBackup(true)));
  auto backup = readLabelFile(path + ".bak");
  ASSERT_TRUE(backup);
  EXPECT_EQ(*backup, someLabels(5));
  EXPECT_EQ(*readLabelFile(path), someLabels(8));
}

TEST(LabelFile, MissingFolderFailsCleanly) {
  test::TempDir dir;
  auto status = writeLabelFile(dir.file("no/such/folder/x.label"), someLabels(3));
  ASSERT_FALSE(status);
  EXPECT_NE(status.message().find("no/such/folder/x.label"), std::string::npos);
  // A "folder" that is a file.
  test::writeRawFile(dir.file("plainfile"), "x", 1);
  EXPECT_FALSE(writeLabelFile(dir.file("plainfile/x.label"), someLabels(3)));
}

TEST(LabelFile, ReadOnlyFolderLeavesTheOldFileIntact) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions; see the disk-full test";
  test::TempDir dir;
  const std::string path = dir.file("x.label");
  ASSERT_TRUE(writeLabelFile(path, someLabels(5)));
  ::chmod(dir.path().c_str(), 0555);
  EXPECT_FALSE(writeLabelFile(path, someLabels(9)));
  ::chmod(dir.path().c_str(), 0755);
  EXPECT_EQ(*readLabelFile(path), someLabels(5));
}

// A full disk, made real with the file-size limit (works for root too): the write fails
// part-way, the previous file stays as it was and no temporary file is left behind.
TEST(LabelFile, DiskFullDuringWriteLeavesTheOldFileIntact) {
  test::TempDir dir;
  const std::string path = dir.file("x.label");
  ASSERT_TRUE(writeLabelFile(path, someLabels(5)));
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const Status status = writeLabelFile(path, someLabels(100000));
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  ASSERT_FALSE(status);
  EXPECT_NE(status.message().find("x.label"), std::string::npos);
  EXPECT_EQ(*readLabelFile(path), someLabels(5));
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace lps
