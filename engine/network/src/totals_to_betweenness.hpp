#pragma once
// Normalised b from fixed-point totals: b = sum_s delta_s / 2^scale / ((N-1)(N-2)).
#include "fixed_point_totals.hpp"
#include "gsx/network/betweenness.hpp"

namespace gsx::network::detail {

// factor multiplies the totals first (N/k for sampled sources; 1 for exact).
Betweenness totals_to_betweenness(const FixedPointTotals& totals, double factor = 1.0);

}  // namespace gsx::network::detail
