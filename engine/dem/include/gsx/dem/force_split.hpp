#pragma once
// How World::compute_forces shares its two phases among a team of threads, and how the shares
// follow the measured time. Each phase splits the particles into contiguous blocks, one per
// thread:
//  - evaluation: thread t evaluates the pairs whose first particle is in its block, and the
//    block's wall contacts;
//  - sums: thread t sums the contacts of its block's particles; its "incoming" pairs are those
//    whose second particle is in the block and whose first particle is before it.
// A barrier separates the phases, so each is balanced on its own. The result's bits depend on
// neither split, only the time does. The blocks start as equal shares of a work estimate (pairs
// plus particles); every kStepsPerSplit steps each thread's share of each phase moves toward what
// it did per second. The estimate alone is poor (the plates' grains head few pairs but have many
// to sum) and the cores of a shared machine can differ in speed by a quarter.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gsx/dem/neighbor_list.hpp"

namespace gsx::dem {

class ForceSplit {
 public:
  static constexpr int kStepsPerSplit = 50;

  // True when split() must run before the next force evaluation by `team` threads.
  bool due(int team) const;
  // The neighbour list changed: the blocks stay as shares, the pair lists must be redone.
  void invalidate() { valid_ = false; }
  // Updates the shares from the time recorded since the last split (if it was for the same
  // team), then places the blocks and lists the incoming pairs.
  void split(const NeighborList& list, int team);

  std::size_t eval_begin(int t) const { return eval_begin_[static_cast<std::size_t>(t)]; }
  std::size_t eval_end(int t) const { return eval_begin_[static_cast<std::size_t>(t) + 1]; }
  std::size_t sum_begin(int t) const { return sum_begin_[static_cast<std::size_t>(t)]; }
  std::size_t sum_end(int t) const { return sum_begin_[static_cast<std::size_t>(t) + 1]; }
  const std::vector<std::int32_t>& incoming(int t) const {
    return incoming_[static_cast<std::size_t>(t)];
  }
  // Thread t's time in each phase of one force evaluation (thread 0 also counts the step).
  void record(int t, double eval_seconds, double sum_seconds);

 private:
  struct alignas(64) ThreadTime {  // one cache line per thread
    double eval = 0, sum = 0;
  };
  // Moves `share` toward each thread's share per second of `seconds`.
  static void follow_time(std::vector<double>& share, const std::vector<double>& seconds);
  static void place_blocks(const std::vector<double>& share, const NeighborList& list,
                           std::vector<std::size_t>& begin);

  int team_ = 0;
  bool valid_ = false;
  int steps_ = 0;
  std::vector<double> eval_share_, sum_share_;
  std::vector<std::size_t> eval_begin_, sum_begin_;
  std::vector<std::vector<std::int32_t>> incoming_;
  std::vector<ThreadTime> time_;
};

}  // namespace gsx::dem
