#pragma once
// Brandes' algorithm (Brandes 2001) run for kLanes sources at once: one level-synchronous
// breadth-first sweep carries kLanes independent lanes (distance, path count, dependency) per
// node, so each adjacency list is read once per batch instead of once per source and the lane
// arithmetic vectorises. The backward sweep pulls: a node sums over its neighbours in adjacency
// order, so every lane's floating-point operations are the same as if its source ran alone; a
// source's contribution therefore depends only on the graph and the source. The forward sweep
// pushes, which is order-independent only while path counts are exact integers (see below).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fixed_point_totals.hpp"
#include "traversal_graph.hpp"

namespace gsx::network::detail {

// Measured on the 7996-node fixture (one thread, AVX-512 host, runs in a row): 8 lanes 1.13 s, 4
// lanes 1.81 s, 16 lanes 6.5 s (16 doubles exceed one 64-byte register and the lane loops stop
// vectorising). Over 8 lanes a node sits at ~3.3 different levels, so wider batches mostly carry
// idle lanes.
inline constexpr int kLanes = 8;
static_assert(kLanes <= 8, "fixed_point_totals.hpp sums a batch's lanes in an int64");

class BatchedBrandes {
 public:
  explicit BatchedBrandes(const TraversalGraph& graph);

  // Adds (sign +1) or subtracts (sign -1) the dependencies and path lengths of up to kLanes
  // distinct sources (internal ids) to totals, which are indexed by internal id.
  void run(std::span<const std::uint32_t> sources, std::int64_t sign, FixedPointTotals& totals);

 private:
  // GCC/Clang vector types: one value per lane, lowered to AVX-512, AVX2 or SSE2 as available.
  // Distances are 32-bit, half the memory traffic of 64-bit ones; their comparison masks are
  // widened to the doubles' width (wide()) where they select path counts.
  typedef std::int32_t LaneDists __attribute__((vector_size(4 * kLanes)));
  typedef std::int64_t LaneWide __attribute__((vector_size(8 * kLanes)));
  typedef double LaneDoubles __attribute__((vector_size(8 * kLanes)));
  // By reference: a 64-byte vector passed by value has a different ABI with and without AVX-512.
  static LaneWide wide(const LaneDists& mask) { return __builtin_convertvector(mask, LaneWide); }
  static bool any(const LaneDists& mask);
  // The true lanes (-1 each) of a mask, or of a sum of masks.
  static std::int64_t count(const LaneDists& masks);

  void start(std::span<const std::uint32_t> sources);
  // Forward sweeps: both fill dist_, sigma_ and the level lists. Push adds path counts in the
  // order nodes were reached, which depends on the batch, so it is used only while every count
  // stays below 2^53, where double sums of integers are exact and order cannot matter; returns
  // false otherwise. Pull sums in adjacency order and is always deterministic.
  bool forward_push();
  void forward_pull();
  // settle_incoming: the push sweep's path counts are in coef_ and move to sigma_ here.
  bool end_level(std::size_t level_end, std::int32_t d, bool settle_incoming);
  void backward(FixedPointTotals& totals, std::int64_t sign);
  void reset();
  void clear_coefficients();
  std::uint32_t next_stamp();

  const TraversalGraph& graph_;
  std::vector<LaneDists> dist_;     // hops from each lane's source; kUnreached if not reached
  std::vector<LaneDoubles> sigma_;  // shortest-path counts; read only where reached
  // Two uses, one array (a smaller working set). During the push sweep: path counts arriving from
  // the level above, added to every lane unmasked; a lane of a node is read once, when it joins
  // a level, and what arrives in it later is never read. Then zeroed. During the backward sweep:
  // (1 + delta) / sigma, filled one level at a time, 0 in lanes below the level being swept, so
  // a node sums its neighbours' coefficients without a level test.
  std::vector<LaneDoubles> coef_;
  std::vector<LaneDoubles> level_coef_;  // the level's new coefficients, until it is done
  std::vector<std::uint32_t> stamp_;     // de-duplication of nodes added to a level (pull)
  std::uint32_t stamp_now_ = 0;
  // Nodes with at least one lane at each level; level d is [level_begin_[d], level_begin_[d+1]).
  // Sized for the worst case (every node at kLanes levels), so appends need no checks.
  std::vector<std::uint32_t> level_nodes_;
  std::size_t level_size_ = 0;
  std::vector<std::size_t> level_begin_;
  std::int64_t path_sum_ = 0;
  std::int64_t pairs_ = 0;
};

// Sum (sign +1) or difference (sign -1) of the contributions of the given distinct sources
// (internal ids, best in increasing order: consecutive ids of the breadth-first numbering are
// near each other, so a batch's lanes share levels), in parallel batches; the result is indexed
// by ORIGINAL node id.
FixedPointTotals sum_sources(const TraversalGraph& graph, std::span<const std::uint32_t> sources,
                             std::int64_t sign, int threads);

}  // namespace gsx::network::detail
