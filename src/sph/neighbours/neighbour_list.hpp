#pragma once
// Compressed neighbour list: the neighbours of particle i are count[i] indices from slot first[i]
// of `indices`, sorted by index, self excluded. The search writes each thread's lists straight
// into its own region of `indices` (csr_builder.hpp), so there are unused slots between regions
// and the lists are in the threads' order, not the particles'. Lists are full: j is in i's list
// exactly when i is in j's, so a pass can gather into particle i alone, without atomics.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sph {

struct NeighbourList {
  std::vector<std::size_t> first;      // by particle: the slot of its first neighbour
  std::vector<std::uint32_t> count;    // by particle: its number of neighbours
  std::vector<std::uint32_t> indices;  // the lists, slot_count() slots
  std::size_t pairs = 0;               // the lists' total length

  std::size_t size() const { return first.size(); }
  std::size_t pair_count() const { return pairs; }
  // Per-pair data kept beside the list is indexed by slot: first[i] + k for i's k-th neighbour.
  std::size_t slot_count() const { return indices.size(); }
  std::span<const std::uint32_t> of(std::size_t i) const { return {indices.data() + first[i], count[i]}; }
};

// The same particles with the same neighbours, however they are laid out.
inline bool operator==(const NeighbourList& a, const NeighbourList& b) {
  if (a.size() != b.size() || a.pair_count() != b.pair_count()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto la = a.of(i), lb = b.of(i);
    if (la.size() != lb.size()) return false;
    for (std::size_t k = 0; k < la.size(); ++k)
      if (la[k] != lb[k]) return false;
  }
  return true;
}

}  // namespace sph
