#pragma once
// Exact solutions the analytic benchmark scenes are compared with.

#include <array>
#include <cmath>
#include <numbers>

namespace sph {

// Taylor-Green vortex in a periodic box [0, L]^2 (Taylor & Green 1937):
//   u = -U e^{bt} cos(2 pi x/L) sin(2 pi y/L),  v = U e^{bt} sin(2 pi x/L) cos(2 pi y/L),
//   b = -8 pi^2 nu / L^2, so the largest speed decays as U exp(-8 pi^2 t / Re), Re = U L / nu.
struct TaylorGreen {
  double U, L, nu;
  double decay(double t) const { return std::exp(-8.0 * std::numbers::pi * std::numbers::pi * nu * t / (L * L)); }
  std::array<double, 2> velocity(double x, double y, double t) const {
    const double k = 2.0 * std::numbers::pi / L, a = U * decay(t);
    return {-a * std::cos(k * x) * std::sin(k * y), a * std::sin(k * x) * std::cos(k * y)};
  }
};

// Start-up of plane Poiseuille flow between plates at y0 and y0 + L driven by a body force F along x
// (Morris, Fox & Zhu 1997, eq. 20), from rest:
//   u(y, t) = F/(2 nu) s (L - s) - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin(pi s (2n+1)/L) e^{-(2n+1)^2 pi^2 nu t / L^2},
// s = y - y0. The series is summed until its terms fall below 1e-12 of the steady peak.
struct PoiseuilleStartup {
  double y0, L, F, nu;
  double steady_peak() const { return F * L * L / (8.0 * nu); }
  double velocity(double y, double t) const {
    const double s = y - y0, pi = std::numbers::pi;
    double u = F / (2.0 * nu) * s * (L - s);
    for (int n = 0; n < 10000; ++n) {
      const double m = 2.0 * n + 1.0;
      const double term = 4.0 * F * L * L / (nu * pi * pi * pi * m * m * m) * std::sin(pi * s * m / L) *
                          std::exp(-m * m * pi * pi * nu * t / (L * L));
      u -= term;
      if (4.0 * F * L * L / (nu * pi * pi * pi * m * m * m) < 1e-12 * steady_peak()) break;
    }
    return u;
  }
};

}  // namespace sph
