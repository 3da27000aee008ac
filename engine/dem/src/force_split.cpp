#include "gsx/dem/force_split.hpp"

#include <algorithm>

namespace gsx::dem {

bool ForceSplit::due(int team) const {
  return !valid_ || team != team_ || steps_ >= kStepsPerSplit;
}

void ForceSplit::record(int t, double eval_seconds, double sum_seconds) {
  ThreadTime& time = time_[static_cast<std::size_t>(t)];
  time.eval += eval_seconds;
  time.sum += sum_seconds;
  if (t == 0) ++steps_;
}

void ForceSplit::follow_time(std::vector<double>& share, const std::vector<double>& seconds) {
  const std::size_t team = share.size();
  std::vector<double> speed(team);
  double total = 0;
  for (std::size_t t = 0; t < team; ++t) {
    if (seconds[t] <= 0) return;  // nothing measured: keep the shares
    speed[t] = share[t] / seconds[t];
    total += speed[t];
  }
  // Halfway to the shares that would have made every thread take the same time (damped against
  // a thread that was descheduled); both sum to 1.
  for (std::size_t t = 0; t < team; ++t) share[t] = 0.5 * share[t] + 0.5 * speed[t] / total;
  // No share below a quarter of an equal one (a slow thread must keep work to be measured on):
  // those below are raised to it and the others scaled down, until none is below.
  const double floor = 0.25 / static_cast<double>(team);
  std::vector<bool> raised(team, false);
  for (std::size_t round = 0; round < team; ++round) {
    double others = 0;
    std::size_t raised_count = 0;
    for (std::size_t t = 0; t < team; ++t) {
      if (raised[t]) {
        ++raised_count;
      } else {
        others += share[t];
      }
    }
    const double scale = (1.0 - static_cast<double>(raised_count) * floor) / others;
    bool raised_one = false;
    for (std::size_t t = 0; t < team; ++t) {
      if (raised[t]) continue;
      share[t] *= scale;
      if (share[t] < floor) {
        share[t] = floor;
        raised[t] = true;
        raised_one = true;
      }
    }
    if (!raised_one) break;
  }
}

void ForceSplit::place_blocks(const std::vector<double>& share, const NeighborList& list,
                              std::vector<std::size_t>& begin) {
  // The work before particle k is estimated as its pairs plus k (a particle's own work, its
  // walls and sums, weighs about one pair).
  const std::vector<std::int32_t>& pair_begin = list.pair_begin();
  const std::size_t n = pair_begin.size() - 1;
  const auto work_before = [&](std::size_t k) { return static_cast<double>(pair_begin[k] + k); };
  const double total = work_before(n);
  const std::size_t team = share.size();
  begin.assign(team + 1, n);
  begin[0] = 0;
  double target = 0;
  std::size_t k = 0;
  for (std::size_t t = 1; t < team; ++t) {
    target += share[t - 1] * total;
    while (k < n && work_before(k) < target) ++k;
    begin[t] = k;
  }
}

void ForceSplit::split(const NeighborList& list, int team) {
  const auto size = static_cast<std::size_t>(team);
  if (team != team_) {
    eval_share_.assign(size, 1.0 / team);
    sum_share_.assign(size, 1.0 / team);
  } else {
    std::vector<double> eval_seconds(size), sum_seconds(size);
    for (std::size_t t = 0; t < size; ++t) {
      eval_seconds[t] = time_[t].eval;
      sum_seconds[t] = time_[t].sum;
    }
    follow_time(eval_share_, eval_seconds);
    follow_time(sum_share_, sum_seconds);
  }
  time_.assign(size, ThreadTime{});
  steps_ = 0;
  team_ = team;
  valid_ = true;
  place_blocks(eval_share_, list, eval_begin_);
  place_blocks(sum_share_, list, sum_begin_);

  // The incoming pairs of each sum block, ascending.
  const std::size_t n = list.pair_begin().size() - 1;
  std::vector<std::int32_t> owner(n);
  for (std::size_t t = 0; t < size; ++t) {
    std::fill(owner.begin() + static_cast<std::ptrdiff_t>(sum_begin_[t]),
              owner.begin() + static_cast<std::ptrdiff_t>(sum_begin_[t + 1]),
              static_cast<std::int32_t>(t));
  }
  incoming_.assign(size, {});
  const std::int32_t* const first = list.first().data();
  const std::int32_t* const second = list.second().data();
  for (std::size_t q = 0; q < list.pair_count(); ++q) {
    const std::int32_t to = owner[static_cast<std::size_t>(second[q])];
    if (to != owner[static_cast<std::size_t>(first[q])]) {
      incoming_[static_cast<std::size_t>(to)].push_back(static_cast<std::int32_t>(q));
    }
  }
}

}  // namespace gsx::dem
