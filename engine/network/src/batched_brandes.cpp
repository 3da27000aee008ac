#include "batched_brandes.hpp"

#include <omp.h>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace gsx::network::detail {
namespace {

constexpr std::int32_t kUnreached = std::numeric_limits<std::int32_t>::max();
constexpr double kExactIntegers = 9007199254740992.0;  // 2^53

}  // namespace

BatchedBrandes::BatchedBrandes(const TraversalGraph& graph)
    : graph_(graph),
      dist_(graph.node_count()),
      sigma_(graph.node_count()),
      coef_(graph.node_count()),
      level_coef_(graph.node_count()),
      stamp_(graph.node_count(), 0),
      level_nodes_(graph.node_count() * kLanes + 1) {
  for (auto& d : dist_) d = LaneDists{} + kUnreached;
  for (auto& s : sigma_) s = LaneDoubles{};
  for (auto& c : coef_) c = LaneDoubles{};
}

bool BatchedBrandes::any(const LaneDists& mask) {
#if defined(__AVX__)
  // One vptest: the portable OR below compiles to a chain of lane extractions.
  static_assert(sizeof(LaneDists) == sizeof(__m256i));
  __m256i m;
  std::memcpy(&m, &mask, sizeof m);
  return _mm256_testz_si256(m, m) == 0;
#else
  std::uint64_t words[sizeof(LaneDists) / 8];
  std::memcpy(words, &mask, sizeof(LaneDists));
  std::uint64_t all = 0;
  for (std::uint64_t w : words) all |= w;
  return all != 0;
#endif
}

std::int64_t BatchedBrandes::count(const LaneDists& masks) {
  std::int64_t n = 0;
  for (int l = 0; l < kLanes; ++l) n -= masks[l];  // a true lane is -1
  return n;
}

void BatchedBrandes::run(std::span<const std::uint32_t> sources, std::int64_t sign,
                         FixedPointTotals& totals) {
  start(sources);
  if (forward_push()) {
    clear_coefficients();
  } else {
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
    level_nodes_[level_size_++] = sources[l];
  }
  level_begin_.push_back(level_size_);
}

// Closes level d+1 (nodes from level_end on): counts its pairs; false if a count is inexact.
bool BatchedBrandes::end_level(std::size_t level_end, std::int32_t d, bool settle_incoming) {
  LaneWide inexact{};
  LaneDists reached{};
  for (std::size_t k = level_end; k < level_size_; ++k) {
    const std::uint32_t w = level_nodes_[k];
    const LaneDists here = dist_[w] == d + 1;
    if (settle_incoming) sigma_[w] = wide(here) ? coef_[w] : sigma_[w];
    inexact |= wide(here) & (sigma_[w] >= kExactIntegers);
    reached += here;  // per lane, minus the number of nodes it reached at d+1
  }
  const std::int64_t count_here = count(reached);
  pairs_ += count_here;
  path_sum_ += (d + 1) * count_here;
  level_begin_.push_back(level_size_);
  LaneDists inexact_lanes = __builtin_convertvector(inexact, LaneDists);
  return !any(inexact_lanes);
}

bool BatchedBrandes::forward_push() {
  const std::uint32_t* offsets = graph_.offsets.data();
  const std::uint32_t* targets = graph_.targets.data();
  LaneDists* dist = dist_.data();
  const LaneDoubles* sigma = sigma_.data();
  LaneDoubles* incoming = coef_.data();
  std::uint32_t* nodes = level_nodes_.data();
  const LaneDoubles zero{};
  const LaneDists unreached = LaneDists{} + kUnreached;
  bool exact = true;
  for (std::int32_t d = 0; level_begin_[d] < level_begin_[d + 1]; ++d) {
    const std::size_t level_end = level_size_;
    std::size_t size = level_size_;
    for (std::size_t k = level_begin_[d]; k < level_end; ++k) {
      const std::uint32_t v = nodes[k];
      const LaneDists at_d = dist[v] == d;
      const LaneDoubles sv = wide(at_d) ? sigma[v] : zero;
      const LaneDists step = at_d ? d + 1 : unreached;
      for (std::uint32_t e = offsets[v]; e < offsets[v + 1]; ++e) {
        const std::uint32_t w = targets[e];
        const LaneDists dw = dist[w];
        // Unmasked: lanes where w is unreached or at d+1 gain v's paths; in lanes where w is
        // at d-1 or d it adds to a value already read (coef_), and sv is 0 off level d.
        incoming[w] += sv;
        dist[w] = dw < step ? dw : step;
        // Branch-free append: whether w is new at this level is unpredictable. w joins the list
        // when this edge first gives it a lane at d+1 (before it, dw had none).
        nodes[size] = w;
        size += any(step < dw) & !any(dw == d + 1);
      }
    }
    level_size_ = size;
    exact = end_level(level_end, d, true) && exact;
  }
  return exact;
}

void BatchedBrandes::forward_pull() {
  const std::uint32_t* offsets = graph_.offsets.data();
  const std::uint32_t* targets = graph_.targets.data();
  const LaneDoubles zero{};
  for (std::int32_t d = 0; level_begin_[d] < level_begin_[d + 1]; ++d) {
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
          s += wide(dist_[targets[f]] == d) ? sigma_[targets[f]] : zero;
        const LaneDists take =
            (dist_[w] == kUnreached) & __builtin_convertvector(s > 0.0, LaneDists);
        dist_[w] = take ? d + 1 : dist_[w];
        sigma_[w] = wide(take) ? s : sigma_[w];
        if (any(take)) level_nodes_[level_size_++] = w;
      }
    }
    end_level(level_end, d, false);
  }
}

void BatchedBrandes::backward(FixedPointTotals& totals, std::int64_t sign) {
  const std::uint32_t* offsets = graph_.offsets.data();
  const std::uint32_t* targets = graph_.targets.data();
  const LaneDists* dist = dist_.data();
  const LaneDoubles* sigma = sigma_.data();
  LaneDoubles* coef = coef_.data();
  LaneDoubles* level_coef = level_coef_.data();
  const double scale = std::ldexp(1.0, totals.scale_bits);
  const LaneDoubles zero{};
  const LaneDoubles one = zero + 1.0;
  const auto levels = static_cast<std::int32_t>(level_begin_.size() - 2);
  // Sources (level 0) are not between anything: stop at level 1.
  for (std::int32_t d = levels - 1; d >= 1; --d) {
    const std::size_t begin = level_begin_[d];
    const std::size_t end = level_begin_[d + 1];
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t v = level_nodes_[k];
      // acc = sum over successors w of (1 + delta_w) / sigma_w; delta_v = sigma_v * acc. In a
      // lane where v is at d its neighbours are at d-1, d or d+1, and only those at d+1 have a
      // coefficient yet; the other lanes of acc are not used.
      LaneDoubles acc{};
      for (std::uint32_t e = offsets[v]; e < offsets[v + 1]; ++e) acc += coef[targets[e]];
      const LaneWide here = wide(dist[v] == d);
      const LaneDoubles sig = here ? sigma[v] : one;
      level_coef[k - begin] = here ? one / sig + acc : coef[v];
      // Rounded once, to the fixed binary point (fixed_point_totals.hpp).
      const LaneWide fixed =
          here ? __builtin_convertvector(sig * acc * scale + 0.5, LaneWide) : LaneWide{};
      std::int64_t sum = 0;  // below kLanes * 2^59 (fixed_point_totals.hpp)
      for (int l = 0; l < kLanes; ++l) sum += fixed[l];
      totals.dependency[v] += sign > 0 ? sum : -sum;
    }
    for (std::size_t k = begin; k < end; ++k) coef[level_nodes_[k]] = level_coef[k - begin];
  }
}

void BatchedBrandes::clear_coefficients() {
  for (std::size_t k = 0; k < level_size_; ++k) coef_[level_nodes_[k]] = LaneDoubles{};
}

void BatchedBrandes::reset() {
  for (std::size_t k = 0; k < level_size_; ++k) {
    const std::uint32_t v = level_nodes_[k];
    dist_[v] = LaneDists{} + kUnreached;
    coef_[v] = LaneDoubles{};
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
