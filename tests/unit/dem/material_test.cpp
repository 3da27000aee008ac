#include "gsx/dem/material.hpp"

#include <gtest/gtest.h>

namespace gsx::dem {
namespace {

TEST(MaterialTable, MixedPairWithoutEntryIsAnErrorNamingBoth) {
  MaterialTable t;
  const int glass = t.add_material("glass", {65e9, 0.25, 2900});
  const int steel = t.add_material("steel", {200e9, 0.3, 7800});
  t.set_pair(glass, glass, {0.87, 0.5});
  t.set_pair(steel, steel, {0.9, 0.3});
  EXPECT_TRUE(t.has_pair(glass, glass));
  EXPECT_FALSE(t.has_pair(glass, steel));
  try {
    t.pair(steel, glass);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("\"glass\""), std::string::npos) << message;
    EXPECT_NE(message.find("\"steel\""), std::string::npos) << message;
  }
  t.set_pair(steel, glass, {0.8, 0.4});
  EXPECT_DOUBLE_EQ(t.pair(glass, steel).friction, 0.4);
  EXPECT_DOUBLE_EQ(t.pair(steel, glass).restitution, 0.8);
  EXPECT_DOUBLE_EQ(t.pair(glass, glass).friction, 0.5);  // survives growing the table
}

TEST(MaterialTable, RejectsBadValuesAndDuplicates) {
  MaterialTable t;
  EXPECT_THROW(t.add_material("x", {0, 0.25, 2900}), ConfigError);
  EXPECT_THROW(t.add_material("x", {65e9, 0.6, 2900}), ConfigError);
  EXPECT_THROW(t.add_material("x", {65e9, 0.25, -1}), ConfigError);
  const int a = t.add_material("a", {65e9, 0.25, 2900});
  EXPECT_THROW(t.add_material("a", {65e9, 0.25, 2900}), ConfigError);
  EXPECT_THROW(t.set_pair(a, a, {0, 0.5}), ConfigError);
  EXPECT_THROW(t.set_pair(a, a, {1.2, 0.5}), ConfigError);
  EXPECT_THROW(t.set_pair(a, a, {0.9, -0.1}), ConfigError);
  t.set_pair(a, a, {0.9, 0.1});
  EXPECT_THROW(t.set_pair(a, a, {0.9, 0.1}), ConfigError);
  EXPECT_EQ(t.find("a"), a);
  EXPECT_FALSE(t.find("b").has_value());
}

TEST(MaterialTable, ReplacesTheFrictionOfAPairThatHasAnEntry) {
  MaterialTable t;
  const int glass = t.add_material("glass", {65e9, 0.25, 2900});
  const int steel = t.add_material("steel", {200e9, 0.3, 7800});
  t.set_pair(glass, steel, {0.8, 0.4});
  t.set_friction(steel, glass, 0.1);
  EXPECT_DOUBLE_EQ(t.pair(glass, steel).friction, 0.1);
  EXPECT_DOUBLE_EQ(t.pair(steel, glass).friction, 0.1);
  EXPECT_DOUBLE_EQ(t.pair(glass, steel).restitution, 0.8);
  EXPECT_THROW(t.set_friction(glass, steel, -0.1), ConfigError);
  EXPECT_THROW(t.set_friction(glass, glass, 0.1), ConfigError);  // no entry
}

}  // namespace
}  // namespace gsx::dem
