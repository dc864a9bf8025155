#pragma once
// The one traversal of the neighbour list: it owns the OpenMP loop over particles and the pair
// geometry, and hands each pair to a pure pair function. Lists are full, so every pass gathers
// into particle i only: no atomics, and sums are deterministic on any thread count.

#include <cmath>
#include <cstddef>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/parallel.hpp"
#include "sph/particles/particle_store.hpp"

namespace sph {

// Pair geometry for particle i and neighbour j: dx = x_i - x_j, r2 = |x_i - x_j|^2, h = h_ij
// (the symmetric mean, so pair terms stay antisymmetric with mixed h). `pair` is the pair's place
// in the list, for per-pair tables such as KernelTable.
struct PairGeometry {
  std::size_t j, pair;
  double dx, dy, r2, h;
  double r() const { return std::sqrt(r2); }
};

// Calls pair(PairGeometry) for every neighbour j of particle i.
template <class Pair>
inline void for_each_neighbour(const ParticleStore& s, const NeighbourList& list, std::size_t i, Pair&& pair) {
  const double xi = s.x[i], yi = s.y[i], hi = s.h[i];
  const std::size_t begin = list.offsets[i], end = list.offsets[i + 1];
  for (std::size_t k = begin; k < end; ++k) {
    const std::uint32_t j = list.indices[k];
    const double dx = xi - s.x[j], dy = yi - s.y[j];
    pair(PairGeometry{j, k, dx, dy, dx * dx + dy * dy, 0.5 * (hi + s.h[j])});
  }
}

}  // namespace sph
