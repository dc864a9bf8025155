#pragma once
// Monaghan's artificial pressure (2000), the paper's (20)-(21): a repulsion that grows as a pair
// comes closer than the spacing, added to the pressure term of (16):
//   dv_i/dt += -sum_j m_j R_ij f_ij^n grad_i W_ij,   f_ij = W(r_ij) / W(dp_ij),  R_ij = R_i + R_j,
//   R_i = eps |P_i| / rho_i^2            for P_i < 0 (the tensile instability's regime),
//   R_i = eps_positive P_i / rho_i^2     for P_i >= 0.
// The rule for the two signs is the one PySPH (MomentumEquation's tensile correction) and
// DualSPHysics (GetKernelCubic_Tensil) implement, with eps = 0.2 and eps_positive = 0.01; the
// paper writes R_i = eps |P_i| / rho_i^2 for both. dp_ij is the pair's own spacing
// (the mean of the two particle_spacing), so split particles are compared with their own spacing.

#include "sph/particles/particle_store.hpp"
#include "sph/physics/terms/term.hpp"

namespace sph {

struct ArtificialPressure {
  static constexpr std::string_view name = "artificial_pressure";
  static constexpr PairColumns columns{.kernel_ratio = true};

  double eps = 0.2;
  double eps_positive = 0.01;
  int n = 4;

  void resize(std::size_t count) { R.resize(count); }
  void prepare(const ParticleStore& s, std::size_t i) {
    const double p_over_rho2 = s.p[i] / (s.rho[i] * s.rho[i]);
    R[i] = p_over_rho2 < 0.0 ? -eps * p_over_rho2 : eps_positive * p_over_rho2;
  }
  void add(const ParticleStore& s, const Pair& p, Vec2& a) const {
    const double c = s.m[p.j] * (R[p.i] + R[p.j]) * integer_power(p.kernel_ratio, n);
    a.x -= c * (p.F * p.dx);
    a.y -= c * (p.F * p.dy);
  }

  std::vector<double> R;
};

}  // namespace sph
