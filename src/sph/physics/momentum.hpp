#pragma once
// Momentum equation (16) for fluid particles:
//   dv_i/dt = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij                     (pressure)
//             + sum_j m_j (mu eps_i/rho_i^2 + mu eps_j/rho_j^2) . grad_i W_ij           (Newtonian stress)
//             - sum_j m_j Pi_ij grad_i W_ij                                           (artificial viscosity)
//             + g
// Artificial viscosity (Monaghan 1992), only for approaching pairs (v_ij . x_ij < 0):
//   Pi_ij = -alpha c0 mu_ij / rho_bar,  mu_ij = h_ij v_ij . x_ij / (r_ij^2 + 0.01 h_ij^2),
// with the reference sound speed c0 for c_bar (as DualSPHysics does). Wall particles do not move:
// their acceleration is zero.

#include <vector>

#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

struct MomentumParameters {
  double gravity_x = 0.0, gravity_y = -9.81;
  double mu = 0.0;                     // dynamic viscosity [Pa s] (Newtonian term)
  double artificial_viscosity = 0.0;   // alpha
  double c0 = 0.0;                     // reference sound speed, for the artificial viscosity
};

template <bool kNewtonian, bool kArtificialViscosity>
class MomentumPass final : public Pass {
 public:
  MomentumPass(const PairTable& table, MomentumParameters parameters) : table_(table), par_(parameters) {}
  std::string_view name() const override {
    if constexpr (kNewtonian && kArtificialViscosity) return "momentum_pressure_newtonian_artificial_viscosity";
    if constexpr (kNewtonian) return "momentum_pressure_newtonian";
    if constexpr (kArtificialViscosity) return "momentum_pressure_artificial_viscosity";
    return "momentum_pressure";
  }
  void run(ParticleStore& s, const NeighbourList& list) override {
    const std::size_t n = s.size();
    // P/rho^2 (and mu eps/rho^2) once per particle, so the pair loop only adds.
    p_over_rho2_.resize(n);
    if constexpr (kNewtonian) {
      txx_.resize(n);
      txy_.resize(n);
      tyy_.resize(n);
    }
    parallel_for_particles(n, [&](std::size_t i) {
      const double inv_rho2 = 1.0 / (s.rho[i] * s.rho[i]);
      p_over_rho2_[i] = s.p[i] * inv_rho2;
      if constexpr (kNewtonian) {
        txx_[i] = par_.mu * s.eps_xx[i] * inv_rho2;
        txy_[i] = par_.mu * s.eps_xy[i] * inv_rho2;
        tyy_[i] = par_.mu * s.eps_yy[i] * inv_rho2;
      }
    });

    parallel_for_particles(n, [&](std::size_t i) {
      if (s.kind[i] != ParticleKind::fluid) {
        s.ax[i] = s.ay[i] = 0.0;
        return;
      }
      double ax = 0.0, ay = 0.0;
      const double pi = p_over_rho2_[i];
      for_each_pair(table_, list, i, [&](const PairTerm& g) {
        const std::size_t j = g.j;
        const double gx = g.F * g.dx, gy = g.F * g.dy;
        double pair_pressure = pi + p_over_rho2_[j];
        if constexpr (kArtificialViscosity) {
          const double vdotx = (s.vx[i] - s.vx[j]) * g.dx + (s.vy[i] - s.vy[j]) * g.dy;
          if (vdotx < 0.0) {
            const double h = 0.5 * (s.h[i] + s.h[j]);
            const double mu_ij = h * vdotx / (g.r2() + 0.01 * h * h);
            pair_pressure += -par_.artificial_viscosity * par_.c0 * mu_ij / (0.5 * (s.rho[i] + s.rho[j]));
          }
        }
        ax -= s.m[j] * pair_pressure * gx;
        ay -= s.m[j] * pair_pressure * gy;
        if constexpr (kNewtonian) {
          const double sxx = txx_[i] + txx_[j], sxy = txy_[i] + txy_[j], syy = tyy_[i] + tyy_[j];
          ax += s.m[j] * (sxx * gx + sxy * gy);
          ay += s.m[j] * (sxy * gx + syy * gy);
        }
      });
      s.ax[i] = ax + par_.gravity_x;
      s.ay[i] = ay + par_.gravity_y;
    });
  }

 private:
  const PairTable& table_;
  MomentumParameters par_;
  std::vector<double> p_over_rho2_, txx_, txy_, tyy_;
};

}  // namespace sph
