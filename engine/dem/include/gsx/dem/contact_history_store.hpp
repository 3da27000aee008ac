#pragma once
// The tangential history of the contacts (eq. 4's accumulated tangential displacement xi, and
// whether the contact touched at the latest force evaluation), the only contact state that
// outlives a step. Kept per pair of the neighbour list, so that the force loop reads and writes it
// by pair index, and per particle x wall slot; handed over by (i, j) when the list is rebuilt, so
// that the history, hence the results, do not depend on when the list was rebuilt.
#include <cstdint>
#include <span>
#include <vector>

#include "gsx/dem/contact_history.hpp"
#include "gsx/dem/neighbor_list.hpp"

namespace gsx::dem {

class ContactHistoryStore {
 public:
  // Sizes the wall slots (all untouched): particles x walls, slot i * walls + k.
  void reset_walls(std::size_t particles, std::size_t walls);
  // Call before the neighbour list is rebuilt: keeps its pairs' history to hand over.
  void keep_for_hand_over(const NeighborList& list);
  // Call after: the rebuilt list's pairs take the kept history of the same (i, j); new pairs
  // start untouched.
  void hand_over(const NeighborList& list, int threads);

  // Every touching contact, sorted by (i, j) with walls (j < 0) after the particle partners of i.
  std::vector<ContactHistoryEntry> entries(const NeighborList& list) const;
  // Entries to apply once the list is built (a checkpoint's, before World::resume()).
  void set_pending(std::span<const ContactHistoryEntry> entries);
  // Applies them to `list`'s pairs and the wall slots. Throws ConfigError for a particle or wall
  // that does not exist or a pair that is not in the list.
  void apply_pending(const NeighborList& list, std::size_t particles);

  // For the force loop: per pair of the list, and per wall slot.
  Vec3* pair_xi() { return pair_xi_.data(); }
  std::uint8_t* pair_touching() { return pair_touching_.data(); }
  Vec3* wall_xi() { return wall_xi_.data(); }
  std::uint8_t* wall_touching() { return wall_touching_.data(); }
  bool pair_touches(std::size_t pair) const { return pair_touching_[pair] != 0; }
  bool wall_touches(std::size_t slot) const { return wall_touching_[slot] != 0; }

 private:
  std::size_t walls_ = 0;
  std::vector<Vec3> pair_xi_;
  std::vector<std::uint8_t> pair_touching_;
  std::vector<Vec3> wall_xi_;
  std::vector<std::uint8_t> wall_touching_;
  // The previous list's pairs and history, between keep_for_hand_over() and hand_over().
  std::vector<std::int32_t> old_second_, old_pair_begin_;
  std::vector<Vec3> old_xi_;
  std::vector<std::uint8_t> old_touching_;
  std::vector<ContactHistoryEntry> pending_;
};

}  // namespace gsx::dem
