#pragma once
// Compressed (CSR) neighbour list: the neighbours of particle i are
// indices[offsets[i] .. offsets[i+1]), sorted by index, self excluded. Lists are full: j is in i's
// list exactly when i is in j's, so a pass can gather into particle i alone, without atomics.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sph {

struct NeighbourList {
  std::vector<std::size_t> offsets;     // size() + 1 entries
  std::vector<std::uint32_t> indices;   // pair_count() entries

  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t pair_count() const { return offsets.empty() ? 0 : offsets.back(); }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {indices.data() + offsets[i], offsets[i + 1] - offsets[i]};
  }
};

}  // namespace sph
