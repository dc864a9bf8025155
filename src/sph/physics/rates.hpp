#pragma once
// Velocity-gradient sums of one evaluation, in one traversal:
//  - continuity (17): drho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij
//  - strain rate (the sums under (16)), with V_j = m_j / rho_j and v_ji = v_j - v_i:
//      eps^ab = sum V_j v_ji^b dW/dx^a + sum V_j v_ji^a dW/dx^b - 2/3 (sum V_j v_ji . grad W) delta^ab
//    The 2/3 is the paper's and is right for plane flow of a real (3D) fluid under Stokes'
//    hypothesis; it is not the 2/d of a strictly 2D fluid.
// Wall and outlet particles get both, from their fluid neighbours only (as DualSPHysics's
// boundary-fluid interaction): their density follows continuity (dynamic boundaries, Crespo) and
// their strain rate carries the wall's shear into the viscous force. Two boundary particles never
// move relative to each other, and an outflow layer's velocity is a condition for the fluid, not
// motion: counting their pairs would compress the boundary without end.

#include <vector>

#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

template <bool kContinuity, bool kStrainRate>
class RatesPass final : public Pass {
  static_assert(kContinuity || kStrainRate, "a rates pass with nothing to compute");

 public:
  explicit RatesPass(const PairTable& table) : table_(table) {}
  std::string_view name() const override {
    return kContinuity && kStrainRate ? "continuity_and_strain_rate" : kContinuity ? "continuity" : "strain_rate";
  }
  void run(ParticleStore& s, const NeighbourList& list) override {
    if constexpr (kStrainRate) {  // V_j = m_j / rho_j once per particle
      volume_.resize(s.size());
      parallel_for_particles(s.size(), [&](std::size_t i) { volume_[i] = s.m[i] / s.rho[i]; });
    }
    parallel_for_particles(s.size(), [&](std::size_t i) {
      const bool boundary = s.kind[i] != ParticleKind::fluid;
      const double vxi = s.vx[i], vyi = s.vy[i];
      double drho = 0.0, sxx = 0.0, sxy = 0.0, syx = 0.0, syy = 0.0;  // s_ab = sum V_j v_ji^b dW/dx^a
      for_each_pair(table_, list, i, [&](const PairTerm& g) {
        if (boundary && s.kind[g.j] != ParticleKind::fluid) return;
        const double gx = g.F * g.dx, gy = g.F * g.dy;  // grad_i W_ij
        const double vjx = s.vx[g.j] - vxi, vjy = s.vy[g.j] - vyi;
        if constexpr (kContinuity) drho -= s.m[g.j] * (vjx * gx + vjy * gy);
        if constexpr (kStrainRate) {
          const double V = volume_[g.j];
          sxx += V * vjx * gx;
          sxy += V * vjy * gx;
          syx += V * vjx * gy;
          syy += V * vjy * gy;
        }
      });
      if constexpr (kContinuity) s.drho_dt[i] = drho;
      if constexpr (kStrainRate) {
        const double third_div = (2.0 / 3.0) * (sxx + syy);
        s.eps_xx[i] = 2.0 * sxx - third_div;
        s.eps_yy[i] = 2.0 * syy - third_div;
        s.eps_xy[i] = sxy + syx;
      }
    });
  }

 private:
  const PairTable& table_;
  std::vector<double> volume_;
};

}  // namespace sph
