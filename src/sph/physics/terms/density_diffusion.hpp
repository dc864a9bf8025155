#pragma once
// Density diffusion (delta-SPH), added to the continuity rate of fluid particles:
//   Molteni & Colagrossi (2009):
//     drho_i/dt += 2 delta h_ij c0 sum_j (rho_i - rho_j) V_j (x_ij . grad_i W_ij) / (r_ij^2 + eta^2)
//   Fourtakas et al. (2019) subtract the hydrostatic part of the density difference, so that a
//   fluid at rest (where rho varies with depth) is not diffused towards uniform density:
//     rho_i - rho_j  ->  (rho_i - rho_j) - rho^H_ij,   rho^H_ij = rho0 g . x_ij / c0^2,
// the density difference that the hydrostatic pressure difference rho0 g . x_ij makes at the
// sound speed c0. DualSPHysics (DDT 2, 3) maps it through Tait, rho0 [(1 + a)^(1/gamma) - 1] with
// a = gamma g . x_ij / c0^2 (below 1e-3 across a kernel in the built-in scenes); ours is its first
// order, and odd in x_ij, so that the term is exactly antisymmetric and conserves
// sum_i V_i rho_i; the two differ by a fraction (1 - 1/gamma) a / 2 of the correction.
// eta^2 = 0.01 h_ij^2 keeps close pairs finite.
// From fluid neighbours and an open boundary's buffer particles, whose densities are the fluid's
// (prescribed or extrapolated), so that the fluid at an opening has its full stencil: a one-sided
// sum would pull its density towards the interior's and hold back a flow the opening draws. Not
// from walls: the dynamic boundary particles' densities carry the wall's pressure, they are not
// samples of the fluid's (DualSPHysics's DDT 3 does the same).

#include "sph/particles/particle_store.hpp"
#include "sph/physics/terms/term.hpp"

namespace sph {

template <bool kHydrostatic>
struct DensityDiffusion {
  static constexpr std::string_view name = kHydrostatic ? "density_diffusion_fourtakas" : "density_diffusion_molteni";
  static constexpr PairColumns columns{};
  static constexpr RateOutput output = RateOutput::density_rate;

  double delta = 0.1;
  double c0 = 0.0;
  // For the hydrostatic correction: rho0 g / c0^2.
  double hydrostatic_x = 0.0, hydrostatic_y = 0.0;

  void resize(std::size_t n) { volume.resize(n); }
  void prepare(const ParticleStore& s, std::size_t i) { volume[i] = s.m[i] / s.rho[i]; }
  void add(const ParticleStore& s, const Pair& p, bool boundary_i, RateSums& sum) const {
    if (boundary_i || (s.kind[p.j] != ParticleKind::fluid && s.kind[p.j] != ParticleKind::buffer)) return;
    double difference = s.rho[p.i] - s.rho[p.j];
    if constexpr (kHydrostatic) difference -= hydrostatic_x * p.dx + hydrostatic_y * p.dy;
    const double h = 0.5 * (s.h[p.i] + s.h[p.j]), r2 = p.r2();
    sum.drho += 2.0 * delta * h * c0 * difference * volume[p.j] * (p.F * r2) / (r2 + 0.01 * h * h);
  }

  std::vector<double> volume;
};

}  // namespace sph
