// The contacts' tangential history and its hand-over between neighbour lists
// (contact_history_store.hpp).
#include "gsx/dem/contact_history_store.hpp"

#include <algorithm>
#include <string>

#include "gsx/dem/types.hpp"

namespace gsx::dem {

void ContactHistoryStore::reset_walls(std::size_t particles, std::size_t walls) {
  walls_ = walls;
  wall_xi_.assign(particles * walls, Vec3::Zero());
  wall_touching_.assign(particles * walls, 0);
}

void ContactHistoryStore::keep_for_hand_over(const NeighborList& list) {
  old_second_ = list.second();
  old_pair_begin_ = list.pair_begin();
  old_xi_.swap(pair_xi_);
  old_touching_.swap(pair_touching_);
}

void ContactHistoryStore::hand_over(const NeighborList& list, int threads) {
  const std::size_t pairs = list.pair_count();
  pair_xi_.assign(pairs, Vec3::Zero());
  pair_touching_.assign(pairs, 0);
  const std::vector<std::int32_t>& begin = list.pair_begin();
  if (old_pair_begin_.size() != begin.size()) return;  // the first list: nothing to hand over
  const std::int32_t* second = list.second().data();
  const long long n = static_cast<long long>(begin.size()) - 1;
  // Both lists are sorted by (i, j): merge each particle's two runs of partners.
#pragma omp parallel for schedule(static) num_threads(threads) if (n >= 512)
  for (long long i = 0; i < n; ++i) {
    std::int32_t o = old_pair_begin_[i];
    const std::int32_t o_end = old_pair_begin_[i + 1];
    for (std::int32_t q = begin[i]; q < begin[i + 1] && o < o_end; ++q) {
      while (o < o_end && old_second_[o] < second[q]) ++o;
      if (o < o_end && old_second_[o] == second[q]) {
        pair_xi_[q] = old_xi_[o];
        pair_touching_[q] = old_touching_[o];
      }
    }
  }
}

std::vector<ContactHistoryEntry> ContactHistoryStore::entries(const NeighborList& list) const {
  std::vector<ContactHistoryEntry> out;
  const auto& begin = list.pair_begin();
  const auto& second = list.second();
  for (std::size_t i = 0; i + 1 < begin.size(); ++i) {
    for (std::int32_t q = begin[i]; q < begin[i + 1]; ++q) {
      if (pair_touching_[q]) out.push_back({static_cast<std::int32_t>(i), second[q], pair_xi_[q]});
    }
    for (std::size_t k = 0; k < walls_; ++k) {
      const std::size_t slot = i * walls_ + k;
      if (wall_touching_[slot]) {
        out.push_back(
            {static_cast<std::int32_t>(i), wall_partner(static_cast<int>(k)), wall_xi_[slot]});
      }
    }
  }
  return out;
}

void ContactHistoryStore::set_pending(std::span<const ContactHistoryEntry> entries) {
  pending_.assign(entries.begin(), entries.end());
}

void ContactHistoryStore::apply_pending(const NeighborList& list, std::size_t particles) {
  const std::int32_t* begin = list.pair_begin().data();
  const std::vector<std::int32_t>& second = list.second();
  for (const ContactHistoryEntry& e : pending_) {
    if (e.i < 0 || static_cast<std::size_t>(e.i) >= particles) {
      throw ConfigError("contact history: particle " + std::to_string(e.i) + " does not exist");
    }
    if (e.j < 0) {
      const int k = wall_of_partner(e.j);
      if (static_cast<std::size_t>(k) >= walls_) {
        throw ConfigError("contact history: wall " + std::to_string(k) + " does not exist");
      }
      wall_xi_[static_cast<std::size_t>(e.i) * walls_ + k] = e.xi;
      wall_touching_[static_cast<std::size_t>(e.i) * walls_ + k] = 1;
      continue;
    }
    const auto first = second.begin() + begin[e.i];
    const auto last = second.begin() + begin[e.i + 1];
    const auto it = std::lower_bound(first, last, e.j);
    if (it == last || *it != e.j) {
      throw ConfigError("contact history: particles " + std::to_string(e.i) + " and " +
                        std::to_string(e.j) + " are not neighbours in the restored state");
    }
    const std::size_t q = static_cast<std::size_t>(it - second.begin());
    pair_xi_[q] = e.xi;
    pair_touching_[q] = 1;
  }
  pending_.clear();
}

}  // namespace gsx::dem
