#pragma once
// The Lennard-Jones-type repulsion (22) of Monaghan (1994), between fluid particles and wall or
// outflow-layer particles (and, with kFluidPairs, between fluid particles too):
//   dv_i/dt += beta v_max^2 [(r0/r_ij)^n1 - (r0/r_ij)^n2] x_ij / r_ij^2    for r_ij < r0,
// zero beyond. The paper prints the condition as r0/r_ij <= 1, which would switch the force on
// only beyond r0, where it is attractive; Monaghan's force acts inside r0, where it repels. r0 is
// a multiple of the pair's own spacing (the mean of particle_spacing). The paper has n1 = 12, n2 = 6;
// Monaghan (1994) 12 and 4. Boundary particles do not move: from them (22) is an external field
// per unit mass. Between fluid particles of different mass (after splitting) an equal acceleration
// would not conserve momentum; the pair's acceleration is weighted by 2 m_j / (m_i + m_j) (1 for
// equal masses), so that m_i a_i = -m_j a_j.

#include "sph/particles/particle_store.hpp"
#include "sph/physics/terms/term.hpp"

namespace sph {

template <bool kFluidPairs>
struct LennardJonesRepulsion {
  static constexpr std::string_view name = kFluidPairs ? "lennard_jones_all_pairs" : "lennard_jones_boundary";
  static constexpr PairColumns columns{};

  double strength = 0.0;    // beta v_max^2 [m^2/s^2]
  double r0_over_dp = 1.0;  // the cut-off in units of the pair's spacing
  int n1 = 12, n2 = 6;
  double rho0 = 1000.0;

  void resize(std::size_t count) { r0.resize(count); }
  void prepare(const ParticleStore& s, std::size_t i) { r0[i] = r0_over_dp * particle_spacing(s.m[i], rho0); }
  void add(const ParticleStore& s, const Pair& p, Vec2& a) const {
    // An open boundary's buffer particles stand for fluid, not for a wall.
    const bool fluid_j = s.kind[p.j] == ParticleKind::fluid || s.kind[p.j] == ParticleKind::buffer;
    if constexpr (!kFluidPairs) {
      if (fluid_j) return;
    }
    const double r2 = p.r2(), cut = 0.5 * (r0[p.i] + r0[p.j]);
    if (r2 >= cut * cut) return;
    const double q = cut / std::sqrt(r2);
    double c = strength * (integer_power(q, n1) - integer_power(q, n2)) / r2;
    if constexpr (kFluidPairs) {
      if (fluid_j) c *= 2.0 * s.m[p.j] / (s.m[p.i] + s.m[p.j]);
    }
    a.x += c * p.dx;
    a.y += c * p.dy;
  }

  std::vector<double> r0;
};

}  // namespace sph
