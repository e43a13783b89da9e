#include <gtest/gtest.h>

#include "core/log.hpp"
#include "core/result.hpp"

namespace {

ts::Result<int> parsePositive(int v) {
  if (v <= 0) return ts::makeError("value: must be positive, got " + std::to_string(v));
  return v;
}

TEST(Result, CarriesValueOrReason) {
  auto good = parsePositive(3);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  auto bad = parsePositive(-1);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.message(), "value: must be positive, got -1");
}

TEST(Log, SinkCapturesMessages) {
  std::vector<std::string> seen;
  ts::log::setSink([&](ts::log::Level, std::string_view m) { seen.emplace_back(m); });
  ts::log::warn("one");
  ts::log::error("two");
  ts::log::setSink(nullptr);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1], "two");
}

}  // namespace
