#pragma once
// The pair data of one evaluation and the one traversal over it. The first pass of every
// evaluation (PairTablePass) computes, for every pair of the neighbour list, the separation
// x_i - x_j (the minimum image across periodic axes) and the kernel's gradient factor
// (dW/dr)/r at h_ij = (h_i + h_j)/2, so that grad_i W_ij = F (x_i - x_j); the later passes are
// pure pair functions over that table. Lists are full, so every pass gathers into particle i
// only: no atomics, and sums are deterministic on any thread count.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/parallel.hpp"

namespace sph {

struct PairTable {
  std::vector<double> dx, dy;         // x_i - x_j, by pair in the list's order
  std::vector<double> grad_factor;    // (dW/dr)/r
  std::vector<double> W;              // W_ij, only when a pass needs it (summation density)
};

// One pair as a pass sees it: neighbour j of i, the separation x_i - x_j and F.
struct PairTerm {
  std::size_t j;
  double dx, dy, F;
  double r2() const { return dx * dx + dy * dy; }
};

// Calls pair(PairTerm) for every neighbour j of particle i.
template <class Pair>
inline void for_each_pair(const PairTable& t, const NeighbourList& list, std::size_t i, Pair&& pair) {
  const std::size_t end = list.offsets[i + 1];
  for (std::size_t k = list.offsets[i]; k < end; ++k) pair(PairTerm{list.indices[k], t.dx[k], t.dy[k], t.grad_factor[k]});
}

}  // namespace sph
