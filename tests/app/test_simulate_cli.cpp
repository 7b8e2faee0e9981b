// `lps simulate` says which street kind each sequence got, as a user calibrating the simulator
// against real scans needs to know which streets a dataset holds.

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "model/simulation/StreetKindMix.h"
#include "tests/support/RunCommand.h"

namespace lps {
namespace {

std::string nameOf(StreetKind kind) {
  const std::map<StreetKind, std::string> names = {{StreetKind::kResidential, "residential"},
                                                   {StreetKind::kAvenue, "avenue"},
                                                   {StreetKind::kCountryRoad, "country"}};
  return names.at(kind);
}

TEST(SimulateCli, ReportsTheStratifiedStreetKindOfEverySequence) {
  test::TempDir dir;
  const auto r = test::runCommand(test::lpsBinary() + " simulate --out " + dir.path() +
                                  " --sequences 00,01,02,03,04,05,06,07,08,09 --scans 1"
                                  " --seed 7 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto streets = nlohmann::json::parse(r.out).at("streets");
  const auto expected = stratifiedStreetKinds(10, 7);
  ASSERT_EQ(streets.size(), expected.size());
  std::map<std::string, int> count;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const std::string sequence = "0" + std::to_string(i);
    EXPECT_EQ(streets.at(sequence), nameOf(expected[i])) << sequence;
    ++count[streets.at(sequence).get<std::string>()];
  }
  // Ten streets in KITTI's proportions (67 / 10 / 23 %): floor or ceil of each share.
  EXPECT_GE(count["residential"], 6);
  EXPECT_LE(count["residential"], 7);
  EXPECT_GE(count["country"], 2);
  EXPECT_LE(count["country"], 3);
  EXPECT_EQ(count["avenue"], 1);
}

TEST(SimulateCli, AFixedKindIsNamedOnEveryLine) {
  test::TempDir dir;
  const auto r = test::runCommand(test::lpsBinary() + " simulate --out " + dir.path() +
                                  " --sequences 03,04 --scans 1 --seed 2 --street avenue");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("/sequences/03: 1 scans, "), std::string::npos) << r.out;
  std::size_t lines = 0;
  for (std::size_t at = r.out.find("(avenue)\n"); at != std::string::npos;
       at = r.out.find("(avenue)\n", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 2u) << r.out;
}

}  // namespace
}  // namespace lps
