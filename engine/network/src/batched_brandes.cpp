#include "batched_brandes.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace gsx::network::detail {
namespace {

constexpr std::int64_t kUnreached = std::numeric_limits<std::int64_t>::max();
constexpr double kExactIntegers = 9007199254740992.0;  // 2^53

}  // namespace

BatchedBrandes::BatchedBrandes(const TraversalGraph& graph)
    : graph_(graph),
      dist_(graph.node_count()),
      sigma_(graph.node_count()),
      reached_(graph.node_count(), 0),
      coef_(graph.node_count()),
      stamp_(graph.node_count(), 0),
      level_nodes_(graph.node_count() * kLanes + 1) {
  for (auto& d : dist_) d = LaneInts{} + kUnreached;
  for (auto& s : sigma_) s = LaneDoubles{};
  for (auto& c : coef_) c = LaneDoubles{};
}

BatchedBrandes::LaneMask BatchedBrandes::bits(const LaneInts& mask) {
  LaneMask m = 0;
  for (int l = 0; l < kLanes; ++l) m |= LaneMask{mask[l] != 0} << l;
  return m;
}

void BatchedBrandes::run(std::span<const std::uint32_t> sources, std::int64_t sign,
                         FixedPointTotals& totals) {
  start(sources);
  if (!forward_push()) {
    reset();
    start(sources);
    forward_pull();
  }
  backward(totals, sign);
  totals.path_length_sum += sign * path_sum_;
  totals.reachable_pairs += sign * pairs_;
  reset();
}

std::uint32_t BatchedBrandes::next_stamp() {
  if (++stamp_now_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  return stamp_now_;
}

void BatchedBrandes::start(std::span<const std::uint32_t> sources) {
  level_size_ = 0;
  level_begin_.assign(1, 0);
  path_sum_ = 0;
  pairs_ = 0;
  for (std::size_t l = 0; l < sources.size(); ++l) {
    dist_[sources[l]][l] = 0;
    sigma_[sources[l]][l] = 1.0;
    reached_[sources[l]] |= LaneMask{1} << l;
    level_nodes_[level_size_++] = sources[l];
  }
  level_begin_.push_back(level_size_);
}

// Closes level d+1 (nodes from level_end on): counts its pairs; false if a count is inexact.
bool BatchedBrandes::end_level(std::size_t level_end, std::int64_t d) {
  LaneInts inexact{};
  std::int64_t reached = 0;
  for (std::size_t k = level_end; k < level_size_; ++k) {
    const std::uint32_t w = level_nodes_[k];
    const LaneInts here = dist_[w] == d + 1;
    inexact |= here & (sigma_[w] >= kExactIntegers);
    reached += std::popcount(bits(here));
  }
  pairs_ += reached;
  path_sum_ += (d + 1) * reached;
  level_begin_.push_back(level_size_);
  return bits(inexact) == 0;
}

bool BatchedBrandes::forward_push() {
  const std::uint32_t* offsets = graph_.offsets.data();
  const std::uint32_t* targets = graph_.targets.data();
  LaneInts* dist = dist_.data();
  LaneDoubles* sigma = sigma_.data();
  LaneMask* reached = reached_.data();
  std::uint32_t* nodes = level_nodes_.data();
  const LaneDoubles zero{};
  const LaneInts unreached = LaneInts{} + kUnreached;
  bool exact = true;
  for (std::int64_t d = 0; level_begin_[d] < level_begin_[d + 1]; ++d) {
    const std::size_t level_end = level_size_;
    std::size_t size = level_size_;
    for (std::size_t k = level_begin_[d]; k < level_end; ++k) {
      const std::uint32_t v = nodes[k];
      const LaneInts at_d = dist[v] == d;
      const LaneMask at_d_bits = bits(at_d);
      const LaneDoubles sv = at_d ? sigma[v] : zero;
      const LaneInts step = at_d ? d + 1 : unreached;
      for (std::uint32_t e = offsets[v]; e < offsets[v + 1]; ++e) {
        const std::uint32_t w = targets[e];
        const LaneInts dw = dist[w];
        // Lanes where w is unreached or at d+1 gain v's paths (sv is 0 off level d, and sigma
        // is 0 where unreached).
        sigma[w] += dw > d ? sv : zero;
        dist[w] = dw < step ? dw : step;
        // Branch-free append: whether w is new at this level is unpredictable. w is listed
        // already if some lane reached it at d+1 before this edge (dw, read above).
        const LaneMask fresh = at_d_bits & ~reached[w];
        reached[w] |= fresh;
        const bool listed = bits(dw == d + 1) != 0;
        nodes[size] = w;
        size += (fresh != 0) & !listed;
      }
    }
    level_size_ = size;
    exact = end_level(level_end, d) && exact;
  }
  return exact;
}

void BatchedBrandes::forward_pull() {
  const std::uint32_t* offsets = graph_.offsets.data();
  const std::uint32_t* targets = graph_.targets.data();
  const LaneDoubles zero{};
  for (std::int64_t d = 0; level_begin_[d] < level_begin_[d + 1]; ++d) {
    const std::uint32_t now = next_stamp();
    const std::size_t level_end = level_size_;
    // Every neighbour of the level is a candidate; it joins level d+1 if some lane reaches it.
    for (std::size_t k = level_begin_[d]; k < level_end; ++k) {
      const std::uint32_t v = level_nodes_[k];
      for (std::uint32_t e = offsets[v]; e < offsets[v + 1]; ++e) {
        const std::uint32_t w = targets[e];
        if (stamp_[w] == now) continue;
        stamp_[w] = now;
        LaneDoubles s{};
        for (std::uint32_t f = offsets[w]; f < offsets[w + 1]; ++f)
          s += dist_[targets[f]] == d ? sigma_[targets[f]] : zero;
        const LaneInts take = (dist_[w] == kUnreached) & (s > 0.0);
        dist_[w] = take ? d + 1 : dist_[w];
        sigma_[w] = take ? s : sigma_[w];
        reached_[w] |= bits(take);
        if (bits(take) != 0) level_nodes_[level_size_++] = w;
      }
    }
    end_level(level_end, d);
  }
}

void BatchedBrandes::backward(FixedPointTotals& totals, std::int64_t sign) {
  const std::uint32_t* offsets = graph_.offsets.data();
  const std::uint32_t* targets = graph_.targets.data();
  const LaneInts* dist = dist_.data();
  const LaneDoubles* sigma = sigma_.data();
  LaneDoubles* coef = coef_.data();
  const double scale = std::ldexp(1.0, totals.scale_bits);
  const LaneDoubles zero{};
  const LaneDoubles one = zero + 1.0;
  const auto levels = static_cast<std::int64_t>(level_begin_.size() - 2);
  // Sources (level 0) are not between anything: stop at level 1.
  for (std::int64_t d = levels - 1; d >= 1; --d) {
    for (std::size_t k = level_begin_[d]; k < level_begin_[d + 1]; ++k) {
      const std::uint32_t v = level_nodes_[k];
      // acc = sum over successors w of (1 + delta_w) / sigma_w; delta_v = sigma_v * acc.
      LaneDoubles acc{};
      for (std::uint32_t e = offsets[v]; e < offsets[v + 1]; ++e)
        acc += dist[targets[e]] == d + 1 ? coef[targets[e]] : zero;
      const LaneInts here = dist[v] == d;
      const LaneDoubles sig = here ? sigma[v] : one;
      coef[v] = here ? one / sig + acc : coef[v];
      // Rounded once, to the fixed binary point (fixed_point_totals.hpp).
      const LaneInts fixed =
          here ? __builtin_convertvector(sig * acc * scale + 0.5, LaneInts) : LaneInts{};
      Int128 sum = 0;
      for (int l = 0; l < kLanes; ++l) sum += fixed[l];
      totals.dependency[v] += sign * sum;
    }
  }
}

void BatchedBrandes::reset() {
  for (std::size_t k = 0; k < level_size_; ++k) {
    const std::uint32_t v = level_nodes_[k];
    dist_[v] = LaneInts{} + kUnreached;
    sigma_[v] = LaneDoubles{};
    reached_[v] = 0;
  }
}

FixedPointTotals sum_sources(const TraversalGraph& graph, std::span<const std::uint32_t> sources,
                             std::int64_t sign, int threads) {
  const std::size_t n = graph.node_count();
  const int team = threads > 0 ? threads : omp_get_max_threads();
  const auto batches = static_cast<std::ptrdiff_t>((sources.size() + kLanes - 1) / kLanes);
  std::vector<FixedPointTotals> per_thread(static_cast<std::size_t>(team), FixedPointTotals(n));
#pragma omp parallel num_threads(team)
  {
    BatchedBrandes worker(graph);
    FixedPointTotals& mine = per_thread[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t b = 0; b < batches; ++b) {
      const std::size_t first = static_cast<std::size_t>(b) * kLanes;
      worker.run(sources.subspan(first, std::min<std::size_t>(kLanes, sources.size() - first)),
                 sign, mine);
    }
  }
  // Integer sums: the merge order cannot change the bits.
  FixedPointTotals total(n);
  for (const FixedPointTotals& part : per_thread) {
    for (std::size_t u = 0; u < n; ++u)
      total.dependency[graph.original_of[u]] += part.dependency[u];
    total.path_length_sum += part.path_length_sum;
    total.reachable_pairs += part.reachable_pairs;
  }
  return total;
}

}  // namespace gsx::network::detail
