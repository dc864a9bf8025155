#pragma once
// The neighbour lists of the boundary particles (walls, outlets, buffers). They take their rates
// from fluid neighbours only (continuity.hpp, newtonian_stress.hpp) and feel no force, so no pass
// but summation density (18) reads a pair of two boundary particles, and their lists hold only
// their fluid neighbours.

#include <cstdint>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/particle_store.hpp"

namespace sph {

// Drops from the lists of the boundary particles their boundary neighbours, in place: the lists
// stay symmetric, and the slots of a list keep their place (first[i] does not move).
void drop_boundary_pairs(const ParticleStore& s, NeighbourList& list);

// Lists the boundary particles from the fluid's lists, after a search that listed the fluid alone:
// j is in i's list exactly when i is in j's (within_support is symmetric in i and j), so a boundary
// particle's fluid neighbours are the fluid particles that list it, and walking the fluid in index
// order appends them sorted, as a search sorts a list. The search then skips the boundary
// particles, most of which (a tank's walls above the water) have no fluid within reach; the lists
// are the same as a search of every particle with drop_boundary_pairs gives.
class BoundaryLists {
 public:
  // The search's `listed`: the fluid particles.
  const std::vector<std::uint8_t>& fluid(const ParticleStore& s);
  // Appends the boundary particles' lists to `list` (a search of the fluid()'s) and makes it a list
  // of every particle.
  void complete(const ParticleStore& s, NeighbourList& list);

 private:
  std::vector<std::uint8_t> fluid_;
  std::vector<std::vector<std::uint64_t>> found_;  // by thread: boundary j << 32 | fluid i, i rising
  std::vector<std::size_t> found_count_;
};

}  // namespace sph
