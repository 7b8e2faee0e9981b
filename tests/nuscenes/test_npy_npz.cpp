// .npy encoding and decoding, and panoptic .npz archives checked by independent readers
// (Info-ZIP's unzip; numpy when it is installed).

#include <gtest/gtest.h>

#include <cstdlib>

#include "model/nuscenes/NpyArray.h"
#include "model/nuscenes/PanopticNpz.h"
#include "model/nuscenes/ZipArchive.h"
#include "tests/support/RunCommand.h"
#include "tests/support/ScanFiles.h"

namespace lps {
namespace {

// A .npy file assembled by hand: magic, version, header length, header text, payload.
std::string handMadeNpy(const std::string& header, const std::string& payload, int major = 1) {
  std::string out = std::string("\x93NUMPY", 6) + static_cast<char>(major) + '\0';
  const std::size_t n = header.size();
  out.push_back(static_cast<char>(n & 0xFF));
  out.push_back(static_cast<char>((n >> 8) & 0xFF));
  if (major >= 2) {
    out.push_back(static_cast<char>((n >> 16) & 0xFF));
    out.push_back(static_cast<char>((n >> 24) & 0xFF));
  }
  return out + header + payload;
}

std::string bytesOf(std::initializer_list<int> v) {
  std::string s;
  for (int b : v) s.push_back(static_cast<char>(b));
  return s;
}

bool haveCommand(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

TEST(Npy, EncodesTheHeaderNumpyWrites) {
  const std::string npy = encodeNpyUint16({1, 17001, 65535});
  // Worked by hand: the 57-character dict, padded with 60 spaces and a newline so that the
  // 10-byte preamble plus the 118-byte header end on a 64-byte boundary.
  const std::string dict = "{'descr': '<u2', 'fortran_order': False, 'shape': (3,), }";
  ASSERT_EQ(dict.size(), 57u);
  const std::string expected = std::string("\x93NUMPY\x01\x00\x76\x00", 10) + dict +
                               std::string(60, ' ') + "\n" +
                               bytesOf({0x01, 0x00, 0x69, 0x42, 0xFF, 0xFF});
  EXPECT_EQ(npy, expected);
  auto back = decodeNpy(npy, "mem");
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->descr, "<u2");
  EXPECT_EQ(back->shape, (std::vector<std::size_t>{3}));
  EXPECT_EQ(back->values, (std::vector<int64_t>{1, 17001, 65535}));
  EXPECT_EQ(encodeNpyUint16({}).size() % 64, 0u);
}

TEST(Npy, DecodesOtherIntegerTypesAndHeaderSpellings) {
  auto u4 = decodeNpy(handMadeNpy("{'descr': '<u4', 'fortran_order': False, 'shape': (2,), }\n",
                                  bytesOf({0x70, 0x11, 0x01, 0x00, 5, 0, 0, 0})),
                      "u4");
  ASSERT_TRUE(u4) << u4.message();
  EXPECT_EQ(u4->values, (std::vector<int64_t>{70000, 5}));

  auto i2_big = decodeNpy(handMadeNpy("{\"shape\":(2,),\"descr\":\">i2\",\"fortran_order\":False}",
                                      bytesOf({0xFF, 0xFE, 0x01, 0x2C})),
                          "i2");
  ASSERT_TRUE(i2_big) << i2_big.message();
  EXPECT_EQ(i2_big->values, (std::vector<int64_t>{-2, 300}));

  auto u1 = decodeNpy(
      handMadeNpy("{'descr': '|u1', 'fortran_order': True, 'shape': (3, 1), }", bytesOf({7, 8, 9})),
      "u1");
  ASSERT_TRUE(u1) << u1.message();
  EXPECT_EQ(u1->shape, (std::vector<std::size_t>{3, 1}));
  EXPECT_EQ(u1->values, (std::vector<int64_t>{7, 8, 9}));

  auto v2 = decodeNpy(handMadeNpy("{'descr': '<i4', 'fortran_order': False, 'shape': (1,), }",
                                  bytesOf({0xFF, 0xFF, 0xFF, 0xFF}), 2),
                      "v2");
  ASSERT_TRUE(v2) << v2.message();
  EXPECT_EQ(v2->values, (std::vector<int64_t>{-1}));
}

TEST(Npy, RejectsWhatItCannotReadWithAReason) {
  const std::string u2_header = "{'descr': '<u2', 'fortran_order': False, 'shape': (2,), }";
  struct Case {
    std::string bytes;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"not numpy at all", "magic"},
      {handMadeNpy("{'descr': '<f4', 'fortran_order': False, 'shape': (1,), }", "abcd"),
       "dtype '<f4'"},
      {handMadeNpy(u2_header, bytesOf({1, 0, 2})), "need 4 data bytes but the file holds 3"},
      {handMadeNpy(u2_header, bytesOf({1, 0, 2, 0, 3, 0})), "holds 6"},
      {handMadeNpy("{'descr': [('a', '<u2')], 'fortran_order': False, 'shape': (1,), }", "ab"),
       "structured"},
      {handMadeNpy("{'descr': '<u2', 'fortran_order': True, 'shape': (2, 2), }",
                   std::string(8, '\0')),
       "fortran_order"},
      {handMadeNpy("{'descr': '<u2', 'shape': (1,), }", "ab"), "lacks 'fortran_order'"},
      {handMadeNpy("{'descr': '<u2', 'fortran_order': False, 'shape': (1,)", "ab"),
       "expected ',' or '}'"},
      {handMadeNpy(u2_header, "abcd", 4), "version 4"},
  };
  for (const auto& c : cases) {
    auto r = decodeNpy(c.bytes, "case.npy");
    ASSERT_FALSE(r) << c.reason;
    EXPECT_NE(r.message().find(c.reason), std::string::npos) << r.message();
    EXPECT_NE(r.message().find("case.npy"), std::string::npos) << r.message();
  }
}

PanopticLabels sampleLabels() {
  PanopticLabels labels(5);
  labels.set(0, 17, 1);   // car instance 1 -> 17001
  labels.set(1, 24, 0);   // driveable surface -> 24000
  labels.set(2, 0, 0);    // noise -> 0
  labels.set(3, 2, 999);  // pedestrian, largest instance -> 2999
  labels.set(4, 31, 0);   // ego -> 31000
  return labels;
}

// data.npy of sampleLabels(), written out by hand.
std::string sampleNpyBytes() {
  const std::string dict = "{'descr': '<u2', 'fortran_order': False, 'shape': (5,), }";
  return std::string("\x93NUMPY\x01\x00\x76\x00", 10) + dict + std::string(60, ' ') + "\n" +
         bytesOf({0x69, 0x42, 0xC0, 0x5D, 0x00, 0x00, 0xB7, 0x0B, 0x18, 0x79});
}

TEST(PanopticNpz, RoundTripThroughAFile) {
  test::TempDir dir;
  const std::string path = dir.file("tok_panoptic.npz");
  ASSERT_TRUE(writePanopticNpz(path, sampleLabels()));
  auto back = readPanopticNpz(path, 5);
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(*back, sampleLabels());
  auto wrong_count = readPanopticNpz(path, 6);
  ASSERT_FALSE(wrong_count);
  EXPECT_NE(wrong_count.message().find("holds 5 labels but the scan has 6"), std::string::npos);
  // The same labels always give the same archive bytes (fixed member time).
  const std::string first = test::readWholeFileForTest(path);
  ASSERT_TRUE(writePanopticNpz(dir.file("again.npz"), sampleLabels()));
  EXPECT_EQ(test::readWholeFileForTest(dir.file("again.npz")), first);
}

TEST(PanopticNpz, UnzipSeesDataNpyWithTheExactBytes) {
  if (!haveCommand("unzip")) GTEST_SKIP() << "unzip (Debian package unzip) is not installed";
  test::TempDir dir;
  const std::string path = dir.file("tok_panoptic.npz");
  ASSERT_TRUE(writePanopticNpz(path, sampleLabels()));
  const auto list = test::runCommand("unzip -Z1 " + path);
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(list.out, "data.npy\n");
  const auto verbose = test::runCommand("unzip -v " + path);
  ASSERT_EQ(verbose.exit_code, 0) << verbose.err;
  EXPECT_NE(verbose.out.find("Defl"), std::string::npos) << verbose.out;  // compressed
  const auto integrity = test::runCommand("unzip -tq " + path);
  EXPECT_EQ(integrity.exit_code, 0) << integrity.out << integrity.err;
  const auto piped = test::runCommand("unzip -p " + path + " data.npy");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.out, sampleNpyBytes());
}

TEST(PanopticNpz, NumpyReadsTheValues) {
  if (std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3 with numpy is not installed";
  }
  test::TempDir dir;
  const std::string path = dir.file("tok_panoptic.npz");
  ASSERT_TRUE(writePanopticNpz(path, sampleLabels()));
  const auto r =
      test::runCommand("/usr/bin/python3 -c \"import numpy; a = numpy.load('" + path +
                       "')['data']; print(a.dtype, a.shape, ' '.join(str(v) for v in a))\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "uint16 (5,) 17001 24000 0 2999 31000\n");
}

// Python's own zipfile module (no numpy needed): the member, its CRC and the uint16 payload.
TEST(PanopticNpz, PythonZipfileReadsTheMember) {
  if (!haveCommand("python3")) GTEST_SKIP() << "python3 is not installed";
  test::TempDir dir;
  const std::string path = dir.file("tok_panoptic.npz");
  ASSERT_TRUE(writePanopticNpz(path, sampleLabels()));
  const std::string script = dir.file("read.py");
  const std::string code =
      "import sys, zipfile, struct\n"
      "z = zipfile.ZipFile(sys.argv[1])\n"
      "assert z.testzip() is None\n"
      "d = z.read('data.npy')\n"
      "n = struct.unpack('<H', d[8:10])[0]\n"
      "print(z.namelist(), d[:8] == b'\\x93NUMPY\\x01\\x00', (10 + n) % 64,\n"
      "      d[10:10 + n].decode().strip())\n"
      "print(list(struct.unpack('<5H', d[10 + n:])))\n";
  test::writeRawFile(script, code.data(), code.size());
  const auto r = test::runCommand("python3 " + script + " " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "['data.npy'] True 0 {'descr': '<u2', 'fortran_order': False, 'shape': (5,), }\n"
            "[17001, 24000, 0, 2999, 31000]\n");
}

TEST(PanopticNpz, CorruptArchivesAreErrors) {
  test::TempDir dir;
  PanopticLabels many(2000);
  for (std::size_t i = 0; i < many.size(); ++i) many.set(i, (i * 7) % 32, (i * 13) % 50);
  const std::string good = dir.file("good.npz");
  ASSERT_TRUE(writePanopticNpz(good, many));
  const std::string bytes = test::readWholeFileForTest(good);
  ASSERT_GT(bytes.size(), 400u);

  const std::string truncated = dir.file("truncated.npz");
  test::writeRawFile(truncated, bytes.data(), bytes.size() / 2);
  auto r = readPanopticNpz(truncated);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("truncated.npz"), std::string::npos) << r.message();

  std::string flipped = bytes;
  for (std::size_t k = 100; k < 110; ++k) flipped[k] = static_cast<char>(flipped[k] ^ 0x5A);
  const std::string damaged = dir.file("damaged.npz");
  test::writeRawFile(damaged, flipped.data(), flipped.size());
  r = readPanopticNpz(damaged);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("corrupt"), std::string::npos) << r.message();

  const std::string text = dir.file("text.npz");
  test::writeRawFile(text, "hello, not a zip", 16);
  r = readPanopticNpz(text);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("not a valid zip"), std::string::npos) << r.message();
}

// An .npz holding one member, written with libzip, read back through readPanopticNpz.
Result<PanopticLabels> readSingleMemberNpz(const test::TempDir& dir, const std::string& member,
                                           const std::string& npy) {
  auto archive = buildZipArchive({{member, npy}});
  EXPECT_TRUE(archive) << archive.message();
  const std::string path = dir.file("single.npz");
  test::writeRawFile(path, archive->data(), archive->size());
  return readPanopticNpz(path);
}

std::string npyOfOneAxis(const std::string& descr, int count, const std::string& payload) {
  return handMadeNpy("{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" +
                         std::to_string(count) + ",), }",
                     payload);
}

TEST(PanopticNpz, AHugeDeclaredSizeIsRefusedBeforeAllocating) {
  test::TempDir dir;
  const std::string good = dir.file("good.npz");
  ASSERT_TRUE(writePanopticNpz(good, sampleLabels()));
  std::string bytes = test::readWholeFileForTest(good);
  // Uncompressed size: offset 22 of the local header, 24 of the central directory entry.
  const std::size_t central = bytes.find(std::string("PK\x01\x02", 4));
  ASSERT_EQ(bytes.compare(0, 4, std::string("PK\x03\x04", 4)), 0);
  ASSERT_NE(central, std::string::npos);
  for (std::size_t at : {std::size_t{22}, central + 24}) {
    bytes.replace(at, 4, std::string("\xFF\xFF\xFF\x7F", 4));
  }
  test::writeRawFile(dir.file("huge.npz"), bytes.data(), bytes.size());
  auto r = readPanopticNpz(dir.file("huge.npz"));
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("huge.npz"), std::string::npos) << r.message();
  EXPECT_NE(r.message().find("declares 2147483647 bytes"), std::string::npos) << r.message();
}

TEST(PanopticNpz, WrongMemberOrDtypeIsAnError) {
  test::TempDir dir;
  auto r = readSingleMemberNpz(dir, "labels.npy", encodeNpyUint16({1, 2}));
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("no member 'data.npy' (it holds: labels.npy)"), std::string::npos)
      << r.message();

  r = readSingleMemberNpz(dir, "data.npy", npyOfOneAxis("<f4", 1, "abcd"));
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("dtype '<f4'"), std::string::npos) << r.message();

  // int32 holding a negative value, uint32 above 65535: read, then refused.
  r = readSingleMemberNpz(dir, "data.npy",
                          npyOfOneAxis("<i4", 2, bytesOf({1, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF})));
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("point 1 has panoptic value -1"), std::string::npos) << r.message();
  r = readSingleMemberNpz(dir, "data.npy", npyOfOneAxis("<u4", 1, bytesOf({0x70, 0x11, 1, 0})));
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("value 70000"), std::string::npos) << r.message();

  // A uint32 array within range is accepted (what np.savez of an int array gives).
  r = readSingleMemberNpz(dir, "data.npy", npyOfOneAxis("<u4", 1, bytesOf({0x69, 0x42, 0, 0})));
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(r->semantic(0), 17u);
  EXPECT_EQ(r->instance(0), 1u);
}

TEST(PanopticNpz, ValuesOutsideTheFormatAreRefusedAndNothingIsWritten) {
  test::TempDir dir;
  PanopticLabels big_instance(1);
  big_instance.set(0, 17, 1000);
  EXPECT_FALSE(encodeNuScenesPanoptic(big_instance));
  PanopticLabels big_class(1);
  big_class.set(0, 66, 0);  // 66000 > 65535
  EXPECT_FALSE(encodeNuScenesPanoptic(big_class));
  PanopticLabels edge(1);
  edge.set(0, 65, 535);  // 65535 exactly
  auto edge_values = encodeNuScenesPanoptic(edge);
  ASSERT_TRUE(edge_values);
  EXPECT_EQ((*edge_values)[0], 65535);
  const Status s = writePanopticNpz(dir.file("x.npz"), big_instance);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("instance 1000"), std::string::npos) << s.message();
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.npz")));
}

}  // namespace
}  // namespace lps
