#include "util/json_diff.hpp"

#include <gtest/gtest.h>

namespace gsx::util {
namespace {

TEST(JsonDiff, NamesTheChangedLeaves) {
  const auto a = nlohmann::json::parse(
      R"({"loading": {"confining_stress": 1e6, "protocol": "x"}, "seed": 1})");
  const auto b = nlohmann::json::parse(
      R"({"loading": {"confining_stress": 2e6, "protocol": "x"}, "extra": true, "seed": 1})");
  const auto d = json_differences(a, b);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], "extra: unset -> true");
  EXPECT_EQ(d[1], "loading.confining_stress: 1000000.0 -> 2000000.0");
  EXPECT_TRUE(json_differences(a, a).empty());
}

}  // namespace
}  // namespace gsx::util
