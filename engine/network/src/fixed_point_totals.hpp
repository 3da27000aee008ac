#pragma once
// Betweenness sums in fixed point. Each source's dependency delta_s(v) <= N - 2 is rounded once
// to an int64 at 2^scale_bits (scale_bits = 59 - bit_width(N): below 2^59, so that the 8 sources
// of a batch sum in an int64 too) and added to a 128-bit total. Integer sums are associative: any
// thread count, any source order, and subtracting a source's old contribution before adding its new
// one all give the same bits.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gsx::network::detail {

__extension__ typedef __int128 Int128;

inline int scale_bits_for(std::size_t node_count) {
  return 59 - static_cast<int>(std::bit_width(node_count));
}

struct FixedPointTotals {
  explicit FixedPointTotals(std::size_t node_count = 0)
      : dependency(node_count, 0), scale_bits(scale_bits_for(node_count)) {}

  std::vector<Int128> dependency;    // per node (original numbering), at 2^scale_bits
  std::int64_t path_length_sum = 0;  // hops over ordered reachable pairs (signed for updates)
  std::int64_t reachable_pairs = 0;
  int scale_bits = 0;

  FixedPointTotals& operator+=(const FixedPointTotals& other) {
    for (std::size_t v = 0; v < dependency.size(); ++v) dependency[v] += other.dependency[v];
    path_length_sum += other.path_length_sum;
    reachable_pairs += other.reachable_pairs;
    return *this;
  }
};

}  // namespace gsx::network::detail
