#include "cli/liggghts_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cli/commands.hpp"
#include "network_io/liggghts_dump.hpp"

namespace gsx::cli {

dem::Material parse_material_option(const std::string& text) {
  // Each part whole a number (no trailing characters).
  std::vector<double> parts;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    double value = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (error != std::errc() || end != part.data() + part.size() || !std::isfinite(value)) break;
    parts.push_back(value);
  }
  const bool complete =
      (parts.size() == 2 || parts.size() == 3) &&
      std::count(text.begin(), text.end(), ',') + 1 == static_cast<std::ptrdiff_t>(parts.size());
  if (complete && parts[0] > 0 && parts[1] > -1 && parts[1] < 0.5 &&
      (parts.size() == 2 || parts[2] > 0)) {
    return {parts[0], parts[1], parts.size() == 3 ? parts[2] : 0.0};
  }
  throw UserError(fmt::format("--material \"{}\": expected YOUNGS_MODULUS,POISSON_RATIO[,DENSITY] "
                              "in SI, e.g. 65e9,0.25,2650",
                              text),
                  kUsage);
}

std::vector<std::string> compute_keywords_option(const std::string& keywords,
                                                 const std::string& input_script,
                                                 const std::string& command) {
  if (!keywords.empty()) {
    std::vector<std::string> words;
    std::istringstream in(keywords);
    for (std::string k; in >> k;) words.push_back(k);
    return words;
  }
  if (!input_script.empty()) {
    try {
      return network_io::pair_gran_local_keywords(input_script);
    } catch (const std::invalid_argument& e) {
      throw UserError(e.what(), kBadInput);
    }
  }
  throw UserError(fmt::format("{}: a pair/gran/local dump names its columns only c_ID[k]; give the "
                              "compute's keywords (--compute-keywords \"id force delta\") or its "
                              "input script (--liggghts-input)",
                              command),
                  kUsage);
}

}  // namespace gsx::cli
