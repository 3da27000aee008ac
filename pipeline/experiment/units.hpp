#pragma once
// Quantities with units in experiment files ("500 kPa", "0.6 mm/s", "90 um"), converted once at
// parse time to SI (DESIGN.md, The physical model). A bare JSON number is already SI.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gsx::experiment {

// Parses "<number> <unit>" where the unit converts to `si_unit` ("Pa", "m", "m/s", "s", "N",
// "kg/m^3", "1/s"); a bare number is taken as SI. Returns the SI value, or std::nullopt and
// sets `reason` when the text is not such a quantity.
std::optional<double> parse_quantity(std::string_view text, std::string_view si_unit,
                                     std::string& reason);
// The unit spellings accepted for an SI unit, for messages and the schema's patterns.
std::vector<std::string> accepted_units(std::string_view si_unit);

}  // namespace gsx::experiment
