#pragma once
// The pressure term of the momentum equation (16):
//   dv_i/dt += -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij
// with P/rho^2 once per particle, so that the pair only adds.

#include "sph/particles/particle_store.hpp"
#include "sph/physics/terms/term.hpp"

namespace sph {

struct PressureForce {
  static constexpr std::string_view name = "pressure";
  static constexpr PairColumns columns{};

  void resize(std::size_t n) { p_over_rho2.resize(n); }
  void prepare(const ParticleStore& s, std::size_t i) {
    const double inv_rho2 = 1.0 / (s.rho[i] * s.rho[i]);
    p_over_rho2[i] = s.p[i] * inv_rho2;
  }
  void add(const ParticleStore& s, const Pair& p, Vec2& a) const {
    const double c = s.m[p.j] * (p_over_rho2[p.i] + p_over_rho2[p.j]);
    a.x -= c * (p.F * p.dx);
    a.y -= c * (p.F * p.dy);
  }

  std::vector<double> p_over_rho2;
};

}  // namespace sph
