// Status and Result: reading the wrong side throws a logic_error that names it, instead of
// reading an empty optional.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <type_traits>

#include "model/core/Result.h"

namespace lps {
namespace {

Result<int> parsedNumber(bool ok) {
  if (!ok) return badInput("not a number");
  return 42;
}

TEST(ResultAccess, ValueOfSuccessAndErrorOfFailureRead) {
  const Result<int> good = parsedNumber(true);
  ASSERT_TRUE(good.isOk());
  EXPECT_EQ(good.value(), 42);
  EXPECT_EQ(*good, 42);
  EXPECT_TRUE(good.status().isOk());

  const Result<int> bad = parsedNumber(false);
  ASSERT_FALSE(bad.isOk());
  EXPECT_EQ(bad.message(), "not a number");
  EXPECT_EQ(bad.error().kind, ErrorKind::kBadInput);
  EXPECT_EQ(bad.status().message(), "not a number");
}

TEST(ResultAccess, ValueOfAnErrorThrowsWithItsMessage) {
  Result<std::string> bad = badInput("file truncated at byte 12");
  try {
    (void)bad.value();
    FAIL() << "value() of an error did not throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("file truncated at byte 12"), std::string::npos);
  }
  EXPECT_THROW((void)*bad, std::logic_error);
  EXPECT_THROW((void)bad->size(), std::logic_error);
  EXPECT_THROW((void)std::move(bad).value(), std::logic_error);
}

TEST(ResultAccess, ErrorOfASuccessThrows) {
  const Result<int> good = parsedNumber(true);
  EXPECT_THROW((void)good.error(), std::logic_error);
  EXPECT_THROW((void)good.message(), std::logic_error);
  const Status ok = Status::ok();
  EXPECT_THROW((void)ok.error(), std::logic_error);
  EXPECT_THROW((void)ok.message(), std::logic_error);
  const Status failed = internalError("disk full");
  EXPECT_EQ(failed.error().kind, ErrorKind::kInternal);
  EXPECT_EQ(failed.message(), "disk full");
}

}  // namespace
}  // namespace lps
