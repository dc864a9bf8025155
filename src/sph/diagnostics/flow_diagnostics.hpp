#pragma once
// Whole-flow measures for diagnostics.csv: conservation (mass, energy) and stability (density
// error, closest approach, wall penetration).

#include <cstddef>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/geometry/shapes.hpp"

namespace sph {

struct FlowDiagnostics {
  std::size_t fluid_particles = 0;
  double mass = 0.0;              // of the fluid [kg per m of depth]
  double kinetic_energy = 0.0;    // sum m v^2 / 2 over the fluid [J/m]
  double potential_energy = 0.0;  // -sum m g . x over the fluid (zero at the origin) [J/m]
  double max_density_error = 0.0; // max |rho/rho0 - 1| over the fluid
  // Smallest distance between a fluid particle and any neighbour, in units of dp: a clumping
  // (tensile instability) or wall-sticking indicator; 1 on the initial lattice.
  double min_pair_distance_over_dp = 0.0;
  // Fluid particles found behind the inner face of a wall (inside the wall's solid).
  std::size_t wall_penetrations = 0;
};

// `solid_interiors`: the interiors of the scene's tanks; a fluid particle outside every one of
// them is behind a wall (tanks with an open top are open upwards).
struct TankInterior {
  Rectangle interior;
  bool closed_top;
};

FlowDiagnostics measure_flow(const ParticleStore& store, const NeighbourList& neighbours, double rho0,
                             double gravity_x, double gravity_y, double dp, const std::vector<TankInterior>& tanks);

}  // namespace sph
