#pragma once
// Compressed neighbour list: the neighbours of particle i are count[i] indices from slot first[i]
// of `indices`, sorted by index, self excluded. The search writes each thread's lists straight
// into its own region of `indices` (csr_builder.hpp), so there are unused slots between regions
// and the lists are in the threads' order, not the particles'. Lists are full: j is in i's list
// exactly when i is in j's, so a pass can gather into particle i alone, without atomics.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace sph {

struct NeighbourList {
  std::vector<std::size_t> first;      // by particle: the slot of its first neighbour
  std::vector<std::uint32_t> count;    // by particle: its number of neighbours
  std::vector<std::uint32_t> indices;  // the lists, slot_count() slots
  std::size_t pairs = 0;               // the lists' total length
  // The work of the particles before each block of `block` particles, a pair or a particle one
  // unit, and the total last: pair passes give each thread a range of equal work with it
  // (share()). A cell-sorted store bunches its pairs where the fluid is: in a dam break's late
  // flow the upper rows are walls without neighbours, and halves by particle count left one
  // thread most of the pairs.
  static constexpr std::size_t block = 64;
  std::vector<std::size_t> work_before_block;
  // The particles whose lists were built, when a search built only some (local time stepping
  // searches for the particles its sub-step evaluates); empty: every particle's. A pair pass runs
  // over these alone, and leaves the others' results as they were.
  std::vector<std::uint8_t> listed;
  bool has_list(std::size_t i) const { return listed.empty() || listed[i] != 0; }

  std::size_t size() const { return first.size(); }
  std::size_t pair_count() const { return pairs; }
  // Per-pair data kept beside the list is indexed by slot: first[i] + k for i's k-th neighbour.
  std::size_t slot_count() const { return indices.size(); }
  std::span<const std::uint32_t> of(std::size_t i) const { return {indices.data() + first[i], count[i]}; }

  // Sets pairs and work_before_block from count: call it once the counts are final.
  void count_pairs() {
    const std::size_t n = size(), blocks = (n + block - 1) / block;
    work_before_block.assign(blocks + 1, 0);
    pairs = 0;
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t end = std::min(n, (b + 1) * block);
      for (std::size_t i = b * block; i < end; ++i) pairs += count[i];
      work_before_block[b + 1] = pairs + end;
    }
  }

  // Particles [begin, end) of part `part` of `parts`, of about equal work as of the last
  // count_pairs(), in order: consecutive parts meet, and together they cover every particle
  // whatever the counts are now. Equal particle counts for a list it has not seen.
  std::pair<std::size_t, std::size_t> share(std::size_t part, std::size_t parts) const {
    const std::size_t n = size();
    if (work_before_block.size() != (n + block - 1) / block + 1) return {n * part / parts, n * (part + 1) / parts};
    const auto start = [&](std::size_t k) {
      const std::size_t target = work_before_block.back() * k / parts;
      const auto b = std::lower_bound(work_before_block.begin(), work_before_block.end(), target);
      return std::min(n, static_cast<std::size_t>(b - work_before_block.begin()) * block);
    };
    return {part == 0 ? 0 : start(part), part + 1 == parts ? n : start(part + 1)};
  }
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
