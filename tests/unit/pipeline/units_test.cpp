#include "experiment/units.hpp"

#include <gtest/gtest.h>

#include <utility>

namespace gsx::experiment {
namespace {

double parse(const std::string& text, const std::string& unit) {
  std::string reason;
  const auto value = parse_quantity(text, unit, reason);
  EXPECT_TRUE(value.has_value()) << reason;
  return value.value_or(-1.0);
}

TEST(Units, ConvertsToSi) {
  EXPECT_DOUBLE_EQ(parse("500 kPa", "Pa"), 5e5);
  EXPECT_DOUBLE_EQ(parse("0.6 mm/s", "m/s"), 6e-4);
  EXPECT_DOUBLE_EQ(parse("90 um", "m"), 9e-5);
  EXPECT_DOUBLE_EQ(parse("90µm", "m"), 9e-5);
  EXPECT_DOUBLE_EQ(parse("15 ns", "s"), 1.5e-8);
  EXPECT_DOUBLE_EQ(parse("2.9 g/cm^3", "kg/m^3"), 2900.0);
  EXPECT_DOUBLE_EQ(parse("2 mg", "kg"), 2e-6);
  EXPECT_DOUBLE_EQ(parse("  1e6  ", "Pa"), 1e6);
  EXPECT_DOUBLE_EQ(parse("90 \u03bcm", "m"), 9e-5);  // the Greek letter, beside the micro sign
  EXPECT_DOUBLE_EQ(parse("-9.81 m/s^2", "m/s^2"), -9.81);
  EXPECT_DOUBLE_EQ(parse("-9.81 m/s\u00b2", "m/s^2"), -9.81);
}

TEST(Units, RejectsNonFiniteNumbersAndOverflow) {
  std::string reason;
  for (const auto& [text, unit] :
       {std::pair{"inf m", "m"}, {"nan m", "m"}, {"-inf", "m"}, {"1e308 GPa", "Pa"}}) {
    reason.clear();
    EXPECT_FALSE(parse_quantity(text, unit, reason)) << text;
    EXPECT_NE(reason.find("is not a finite number"), std::string::npos) << text << ": " << reason;
  }
}

TEST(Units, RejectsWrongDimensionAndNamesTheChoices) {
  std::string reason;
  EXPECT_FALSE(parse_quantity("5 mm", "Pa", reason));
  EXPECT_NE(reason.find("unit \"mm\" is a m but this value is in Pa"), std::string::npos) << reason;
  EXPECT_NE(reason.find("kPa"), std::string::npos);
}

TEST(Units, RejectsUnknownUnitAndNonNumbers) {
  std::string reason;
  EXPECT_FALSE(parse_quantity("5 furlongs", "m", reason));
  EXPECT_NE(reason.find("unknown unit \"furlongs\""), std::string::npos);
  EXPECT_FALSE(parse_quantity("fast", "m/s", reason));
  EXPECT_NE(reason.find("is not a number with a unit"), std::string::npos);
}

}  // namespace
}  // namespace gsx::experiment
