#pragma once
// The pair data of one evaluation and the one traversal over it. For every pair of the neighbour
// list the passes see the separation x_i - x_j (the minimum image across periodic axes) and the
// kernel's gradient factor (dW/dr)/r at h_ij = (h_i + h_j)/2, so that grad_i W_ij = F (x_i - x_j),
// and the kernel columns that the pass asks for, from the positions and h of the search
// (pair_geometry.hpp): their kernel values stored by the search, or recomputed by each pass. h_ij
// is the symmetric mean, so grad_i W_ij = -grad_j W_ji exactly and every pairwise term below
// conserves momentum (Hernquist & Katz 1989 average the two kernels instead; the mean h is what
// the neighbour criterion uses too). Lists are full, so every pass gathers into particle i only: no
// atomics, and sums are deterministic on any thread count.

#include <omp.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/parallel.hpp"
#include "sph/particles/particle_store.hpp"

namespace sph {

// The kernel columns beyond the gradient that a term may need.
struct PairColumns {
  bool W = false;             // W_ij (summation density)
  bool kernel_ratio = false;  // f_ij = W(r_ij) / W(dp_ij) of (20) (artificial pressure, shifting)

  constexpr PairColumns operator|(PairColumns o) const { return {W || o.W, kernel_ratio || o.kernel_ratio}; }
};

// Whether the pairs' kernel values are recomputed by every pass that reads them or evaluated once
// by the search and stored (pair_geometry.hpp).
enum class PairData { recompute, store };

// One neighbour j of particle i as a pair function sees it.
struct Pair {
  std::size_t i, j;
  double dx, dy;        // x_i - x_j
  double F;             // (dW/dr)/r: grad_i W_ij = F (dx, dy)
  double W;             // W_ij, when the pass asked for it
  double kernel_ratio;  // W(r_ij, h_ij) / W(dp_ij, h_ij), when the pass asked for it
  double r2() const { return dx * dx + dy * dy; }
};

// Computes the pairs of one particle at the state of the last search: every pass of an
// evaluation sees the same pairs, also those that run after a drift (Verlet's second density
// half, shifting), as the schemes are written (time/verlet.cpp).
class PairGeometry {
 public:
  virtual ~PairGeometry() = default;
  // At each search, after the store is sorted: keeps the positions and h the pairs are taken at,
  // and the particles' spacings when a pass reads the kernel ratio.
  virtual void capture(const ParticleStore& store, const NeighbourList& list, PairColumns columns) = 0;
  // Writes the pairs of particle i, in the list's order, with the columns asked for.
  virtual void pairs_of(std::size_t i, const NeighbourList& list, PairColumns columns, Pair* pairs) const = 0;
};

// Calls pair(Pair) for every neighbour j of particle i. One call of the geometry a particle (the
// kernel is its template argument, so its loop is compiled for it) fills a buffer on the stack
// that stays in L1 while the pass reads it; a longer list than it holds (a clump) takes the heap.
// The buffer is page-aligned: at a random offset (the stack's, set per process) its stores and the
// loads of the particles' fields can collide in their low 12 address bits (4K aliasing), which
// slows a step by up to twice (docs/reports/performance.md#4k-aliasing).
// Always inlined into the pass: called out of line, the pass's sums reach it by reference, and
// since any load of a neighbour's field might alias them (both double), every pair would store and
// reload them, a chain through memory.
template <class PairFunction>
[[gnu::always_inline]] inline void for_each_pair(const PairGeometry& geometry, const NeighbourList& list, std::size_t i,
                                                 PairColumns columns, PairFunction&& pair) {
  constexpr std::size_t on_stack = 256;
  const std::size_t count = list.count[i];
  if (count <= on_stack) {
    alignas(4096) Pair pairs[on_stack];  // left uninitialised: pairs_of writes the first count
    geometry.pairs_of(i, list, columns, pairs);
    for (std::size_t k = 0; k < count; ++k) pair(pairs[k]);
  } else {
    std::vector<Pair> pairs(count);
    geometry.pairs_of(i, list, columns, pairs.data());
    for (const Pair& p : pairs) pair(p);
  }
}

// Runs body(i) for i in [0, n), the particles of the list that have one (NeighbourList::listed),
// each thread over a range of about equal pairs (NeighbourList::share): the loop of a pass whose
// work is its pairs. Particles are independent, so the results do not depend on the split.
template <class Body>
void parallel_for_pairs(std::size_t n, const NeighbourList& list, Body&& body) {
  if (list.size() != n)
    throw std::logic_error("a pair pass over " + std::to_string(n) + " particles with the lists of " +
                           std::to_string(list.size()));
#pragma omp parallel if (n >= min_particles_for_threads)
  {
    const auto [begin, end] = list.share(static_cast<std::size_t>(omp_get_thread_num()),
                                         static_cast<std::size_t>(omp_get_num_threads()));
    if (list.listed.empty()) {
      for (std::size_t i = begin; i < end; ++i) body(i);
    } else {
      for (std::size_t i = begin; i < end; ++i)
        if (list.listed[i]) body(i);
    }
  }
}

}  // namespace sph
