#include "experiment/units.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>

namespace gsx::experiment {
namespace {

struct UnitSpelling {
  std::string_view text;
  std::string_view si_unit;
  double factor;
};

// "µ" is the micro sign (U+00B5), "μ" the Greek letter mu (U+03BC): keyboards give either.
constexpr std::array<UnitSpelling, 40> kSpellings{{
    {"m", "m", 1.0},           {"cm", "m", 1e-2},         {"mm", "m", 1e-3},
    {"um", "m", 1e-6},         {"µm", "m", 1e-6},         {"nm", "m", 1e-9},
    {"Pa", "Pa", 1.0},         {"kPa", "Pa", 1e3},        {"MPa", "Pa", 1e6},
    {"GPa", "Pa", 1e9},        {"m/s", "m/s", 1.0},       {"mm/s", "m/s", 1e-3},
    {"um/s", "m/s", 1e-6},     {"µm/s", "m/s", 1e-6},     {"s", "s", 1.0},
    {"ms", "s", 1e-3},         {"us", "s", 1e-6},         {"µs", "s", 1e-6},
    {"ns", "s", 1e-9},         {"N", "N", 1.0},           {"kN", "N", 1e3},
    {"mN", "N", 1e-3},         {"kg/m^3", "kg/m^3", 1.0}, {"kg/m3", "kg/m^3", 1.0},
    {"g/cm^3", "kg/m^3", 1e3}, {"1/s", "1/s", 1.0},       {"Hz", "1/s", 1.0},
    {"kg", "kg", 1.0},         {"g", "kg", 1e-3},         {"N/m", "N/m", 1.0},
    {"kN/m", "N/m", 1e3},      {"mg", "kg", 1e-6},        {"μm", "m", 1e-6},
    {"μm/s", "m/s", 1e-6},     {"μs", "s", 1e-6},         {"min", "s", 60.0},
    {"h", "s", 3600.0},        {"m/s^2", "m/s^2", 1.0},   {"m/s2", "m/s^2", 1.0},
    {"m/s²", "m/s^2", 1.0},
}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<std::string> accepted_units(std::string_view si_unit) {
  std::vector<std::string> units;
  for (const auto& spelling : kSpellings) {
    if (spelling.si_unit == si_unit) units.emplace_back(spelling.text);
  }
  return units;
}

std::optional<double> parse_quantity(std::string_view text, std::string_view si_unit,
                                     std::string& reason) {
  const std::string_view trimmed = trim(text);
  double number = 0.0;
  const auto [end, error] =
      std::from_chars(trimmed.data(), trimmed.data() + trimmed.size(), number);
  if (error != std::errc{}) {
    reason = fmt::format("\"{}\" is not a number with a unit (e.g. \"1.5 {}\")", text,
                         accepted_units(si_unit).empty() ? "" : accepted_units(si_unit).back());
    return std::nullopt;
  }
  const std::string_view unit = trim(std::string_view(end, trimmed.data() + trimmed.size()));
  // from_chars reads "inf" and "nan", and a large number times its unit's factor can overflow.
  const auto finite = [&](double value) -> std::optional<double> {
    if (std::isfinite(value)) return value;
    reason = fmt::format("\"{}\" is not a finite number", text);
    return std::nullopt;
  };
  if (unit.empty()) return finite(number);
  for (const auto& spelling : kSpellings) {
    if (spelling.text == unit) {
      if (spelling.si_unit == si_unit) return finite(number * spelling.factor);
      reason = fmt::format("unit \"{}\" is a {} but this value is in {}; use one of: {}", unit,
                           spelling.si_unit, si_unit, fmt::join(accepted_units(si_unit), ", "));
      return std::nullopt;
    }
  }
  reason = fmt::format("unknown unit \"{}\"; use one of: {}", unit,
                       fmt::join(accepted_units(si_unit), ", "));
  return std::nullopt;
}

}  // namespace gsx::experiment
