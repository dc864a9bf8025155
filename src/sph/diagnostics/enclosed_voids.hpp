#pragma once
// Empty space inside the fluid, for the tensile-void measure and for telling interior fluid from
// fluid near a free surface, at every particle's own spacing s_i = sqrt(m_i / rho0) (so split
// particles are judged at their scale).
//
// A grid of cells half the finest fluid spacing covers the particles (stored in blocks where
// particles are, enclosed_voids.cpp). A fluid particle claims
// the cells whose centres lie within gap s_i / 2 of it, so an unclaimed cell is the centre of an
// empty disc wider than `gap` local spacings. Unclaimed cells reachable (4-connected) from the
// grid's border or from a wall are the outside: the gas above a free surface, a closed tank's
// head space, a gap along a wall. Unclaimed cells not reachable are enclosed voids. Then:
//   borders_outside: an outside cell within gap s_i / 2 + one cell of particle i;
//   borders_void:    an enclosed void cell that close;
//   depth:           the distance from particle i to the nearest outside cell (a chamfer distance,
//                    within 8 % of the Euclidean; at most 1024 cells), to judge whether its kernel
//                    support is full.
// Periodic axes wrap; they have no border.

#include <cstdint>
#include <vector>

#include "sph/neighbours/neighbour_search.hpp"
#include "sph/particles/particle_store.hpp"

namespace sph {

struct VoidMap {
  std::vector<std::uint8_t> borders_outside, borders_void;  // by particle (fluid only; 0 otherwise)
  std::vector<float> depth;                                   // by particle [m] (fluid only)
  std::size_t void_regions = 0;                               // enclosed voids (connected)
  // A fluid particle at the largest enclosed void (by area), when there is one.
  std::size_t largest_void_particle = 0;
};

// `periodicity`: the periodic lengths (0: not periodic), from (x_origin, y_origin) on a wrapped axis.
VoidMap find_enclosed_voids(const ParticleStore& store, double rho0, double gap, Periodicity periodicity,
                            double x_origin, double y_origin);

}  // namespace sph
