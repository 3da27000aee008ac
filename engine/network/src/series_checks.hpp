#pragma once
// Argument checks shared by the time-series functions.
#include <span>
#include <stdexcept>
#include <string>

namespace gsx::network::detail {

inline void check_series(std::span<const double> t, std::span<const double> x, const char* what) {
  if (t.size() != x.size()) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(t.size()) +
                                " times for " + std::to_string(x.size()) + " values");
  }
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      throw std::invalid_argument(std::string(what) + ": times not strictly increasing at sample " +
                                  std::to_string(i));
    }
  }
}

}  // namespace gsx::network::detail
