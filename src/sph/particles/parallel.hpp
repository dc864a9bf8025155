#pragma once
// The OpenMP loop over particles used by every per-particle pass.

#include <cstddef>

namespace sph {

// Below this many particles a parallel region costs more than it saves.
inline constexpr std::size_t min_particles_for_threads = 2048;

// Runs body(i) for i in [0, n). Particles are independent; static schedule because the store is
// sorted by cell and the work per particle is even.
template <class Body>
void parallel_for_particles(std::size_t n, Body&& body) {
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) body(i);
}

}  // namespace sph
