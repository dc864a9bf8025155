// Buffers refilled every step (neighbour indices, pair tables) grow with headroom: the pair count
// creeps up as a flow compresses, and an exact fit would reallocate at each small rise instead of
// once. Keeps the step loop free of heap allocation once a run has warmed up.
#pragma once

#include <cstddef>
#include <vector>

namespace sph {

template <class T>
void resize_with_headroom(std::vector<T>& buffer, std::size_t size) {
  if (size > buffer.capacity()) buffer.reserve(size + size / 4);
  buffer.resize(size);
}

}  // namespace sph
