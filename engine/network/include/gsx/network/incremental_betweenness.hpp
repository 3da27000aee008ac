#pragma once
// Exact betweenness over a series of snapshots that share most of their contacts. A source whose
// breadth-first levels put both ends of every changed contact at the same distance (or both out
// of reach) keeps its dependencies bit for bit; only the other sources are recomputed, their old
// contribution subtracted from the fixed-point totals and the new one added. The result is
// identical, bit for bit, to exact_betweenness on the new graph. When more than
// max_affected_fraction of the sources are affected, the update runs from scratch instead.
#include <cstddef>
#include <memory>

#include "gsx/network/betweenness.hpp"
#include "gsx/network/contact_graph.hpp"

namespace gsx::network {

struct IncrementalOptions {
  BetweennessOptions betweenness{};
  // Recomputing an affected source costs two traversals (old and new graph), so incremental
  // pays off only when fewer than about half of the sources are affected.
  double max_affected_fraction = 0.4;
};

struct UpdateStats {
  bool from_scratch = true;
  std::size_t changed_contacts = 0;  // contacts added plus contacts removed
  std::size_t affected_sources = 0;  // sources recomputed (all of them from scratch)
};

class IncrementalBetweenness {
 public:
  explicit IncrementalBetweenness(IncrementalOptions options = {});
  ~IncrementalBetweenness();
  IncrementalBetweenness(IncrementalBetweenness&&) noexcept;
  IncrementalBetweenness& operator=(IncrementalBetweenness&&) noexcept;

  // b of `graph`; the first call, or a call with another node count, runs from scratch.
  const Betweenness& update(const ContactGraph& graph);
  const UpdateStats& last_update() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace gsx::network
