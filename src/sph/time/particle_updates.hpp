#pragma once
// What every integrator applies when it updates a particle: who moves, the density's floor, the
// rate of h by (26), leapfrog's start. Shared by the schemes' stages (scheme.cpp) and the binned
// leapfrog (binned_leapfrog.cpp).

#include <cstddef>

#include "sph/particles/particle_store.hpp"

namespace sph::detail {

inline bool moves(const ParticleStore& s, std::size_t i) { return s.kind[i] == ParticleKind::fluid; }

// A density after an update: fluid and outflow layers as integrated, walls no lower than the
// floor; an open boundary's buffer keeps the density its opening set (prescribed or extrapolated).
inline double floored_density(const ParticleStore& s, std::size_t i, double rho, double floor) {
  if (s.kind[i] == ParticleKind::buffer) return s.rho[i];
  return s.kind[i] != ParticleKind::wall || rho >= floor ? rho : floor;
}

// (26): dh/dt = -(h / (d rho)) drho/dt, d = 2. Only fluid particles change h: boundary
// particles are a fixed lattice and keep theirs.
inline double smoothing_length_rate(const ParticleStore& s, std::size_t i) {
  return moves(s, i) ? -s.h[i] / (2.0 * s.rho[i]) * s.drho_dt[i] : 0.0;
}

// The half-step state starts from the initial one: dt_{-1} = 0, so v^{1/2} = v^0 + dt/2 a^0.
inline void start_half_steps(ParticleStore& s, bool smoothing_length) {
  s.vx_half = s.vx;
  s.vy_half = s.vy;
  s.rho_half = s.rho;
  if (smoothing_length) s.h_half = s.h;
}

}  // namespace sph::detail
