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

// Pair geometry for particle i and neighbour j: dx = x_i - x_j, r = |x_i - x_j|, h = h_ij.
struct PairGeometry {
  std::size_t j;
  double dx, dy, r, h;
};

// Calls pair(PairGeometry) for every neighbour j of particle i.
template <class Pair>
inline void for_each_neighbour(const ParticleStore& s, const NeighbourList& list, std::size_t i, Pair&& pair) {
  const double xi = s.x[i], yi = s.y[i], hi = s.h[i];
  for (const std::uint32_t j : list.of(i)) {
    const double dx = xi - s.x[j], dy = yi - s.y[j];
    pair(PairGeometry{j, dx, dy, std::sqrt(dx * dx + dy * dy), 0.5 * (hi + s.h[j])});
  }
}

}  // namespace sph
