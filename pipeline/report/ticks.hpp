#pragma once
// Round tick values for an axis.
#include <vector>

namespace gsx::report {

// About `count` round tick values (1, 2, 2.5, 5 x 10^k apart) covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace gsx::report
