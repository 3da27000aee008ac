// User JSON (util/json_input.hpp): deep nesting and repeated keys are refused with a message,
// never a crash or a silently dropped value.
#include "util/json_input.hpp"

#include <gtest/gtest.h>

#include <string>

namespace gsx::util {
namespace {

// "<pointer>: <reason>" of the refusal, "" when the text is accepted.
std::string message_of(const std::string& text) {
  try {
    parse_user_json(text);
  } catch (const JsonInputError& e) {
    return e.pointer() + ": " + e.what();
  }
  return "";
}

TEST(UserJson, RefusesNestingDeeperThanTheLimitWithoutRecursing) {
  const std::string deep = std::string(300000, '[') + std::string(300000, ']');
  EXPECT_NE(message_of(deep).find("nested deeper than 64 levels"), std::string::npos);
  const std::string objects = [] {
    std::string s;
    for (int i = 0; i < 100000; ++i) s += "{\"a\":";
    return s + "1" + std::string(100000, '}');
  }();
  EXPECT_NE(message_of(objects).find("nested deeper"), std::string::npos);
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_EQ(message_of(ok), "");
  EXPECT_EQ(
      message_of("{\"s\": \"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\"}"),
      "");  // brackets inside strings are text
}

TEST(UserJson, RefusesAKeyGivenTwiceInOneObject) {
  EXPECT_EQ(message_of(R"({"timestep": "15 ns", "outputs": {"timestep": 1}})"), "");
  EXPECT_NE(message_of(R"({"timestep": "15 ns", "x": 1, "timestep": "20 ns"})")
                .find("/timestep: the key is given twice"),
            std::string::npos);
  EXPECT_EQ(message_of(R"({"base": {"runs": [{"a": 1}, {"b": 2, "a/~": 3, "a/~": 4}]}})")
                .rfind("/base/runs/1/a~1~0: the key is given twice", 0),
            0u);
  EXPECT_EQ(message_of(R"({"a": [[1, 2], {"k": 1, "k": 2}]})").rfind("/a/1/k:", 0), 0u);
  EXPECT_NE(message_of("{\"a\": [1, 2").find("not valid JSON"), std::string::npos);
}

// Where: the JSON pointer of the value at fault, not "/" and a byte offset.
TEST(UserJson, NamesWhereTheValueAtFaultIs) {
  EXPECT_EQ(message_of(R"({"base": {"shear": {"velocity": 1e999}}})")
                .rfind("/base/shear/velocity: a number is out of range", 0),
            0u);
  EXPECT_EQ(message_of(R"({"sweep": {"s": [1, 2, 1e999]}})").rfind("/sweep/s/2: a number", 0), 0u);
  EXPECT_EQ(message_of(R"({"a": {"b": [1, }})").rfind("/a/b/1: not valid JSON", 0), 0u);
  std::string deep = "{\"a\": ";
  for (int i = 0; i < 70; ++i) deep += "[";
  const std::string refusal = message_of(deep);
  EXPECT_EQ(refusal.rfind("/a/0/0/0/0/0/0/0/0", 0), 0u) << refusal;
  EXPECT_NE(refusal.find("/0: nested deeper than 64 levels"), std::string::npos) << refusal;
}

}  // namespace
}  // namespace gsx::util
