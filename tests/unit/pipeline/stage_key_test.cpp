#include <gtest/gtest.h>

#include "dag/stage.hpp"
#include "util/sha256.hpp"

namespace gsx::dag {
namespace {

using nlohmann::json;

TEST(StageKey, IsTheHashOfLengthPrefixedFields) {
  const json params{{"a", 1}};
  const std::string expected = util::sha256_hex("4:pack7:{\"a\":1}1:12:k11:v");
  EXPECT_EQ(stage_key(StageKind::pack, params, {"k1"}, "v"), expected);
}

TEST(StageKey, ChangesWithEachPart) {
  const json params{{"a", 1}};
  const std::string base = stage_key(StageKind::pack, params, {"k1"}, "v1");
  EXPECT_NE(stage_key(StageKind::consolidate, params, {"k1"}, "v1"), base);
  EXPECT_NE(stage_key(StageKind::pack, json{{"a", 2}}, {"k1"}, "v1"), base);
  EXPECT_NE(stage_key(StageKind::pack, params, {"k2"}, "v1"), base);
  EXPECT_NE(stage_key(StageKind::pack, params, {"k1"}, "v2"), base);
  EXPECT_NE(stage_key(StageKind::pack, params, {}, "k1v1"), base);
  // Object key order does not matter: canonical JSON sorts keys.
  EXPECT_EQ(stage_key(StageKind::pack, json::parse(R"({"b":1,"a":2})"), {}, "v"),
            stage_key(StageKind::pack, json::parse(R"({"a":2,"b":1})"), {}, "v"));
}

TEST(StageKind, NamesRoundTrip) {
  for (auto kind : {StageKind::pack, StageKind::consolidate, StageKind::shear, StageKind::analyze,
                    StageKind::events, StageKind::report}) {
    EXPECT_EQ(parse_kind(kind_name(kind)), kind);
  }
  EXPECT_FALSE(parse_kind("shaer").has_value());
}

}  // namespace
}  // namespace gsx::dag
