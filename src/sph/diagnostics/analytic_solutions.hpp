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

// Start-up of plane Couette flow between a fixed plate at y0 and one at y0 + L set moving at U
// along x at t = 0, from rest (the same series method, Morris, Fox & Zhu 1997, eq. 21):
//   u(y, t) = U s/L + sum_{n >= 1} 2 U (-1)^n / (n pi) sin(n pi s/L) e^{-n^2 pi^2 nu t / L^2},
// s = y - y0. Summed until a term's bound falls below 1e-12 U (at most 10^4 terms: at t = 0 the
// series converges only as 1/n).
struct CouetteStartup {
  double y0, L, U, nu;
  double steady_peak() const { return U; }
  double velocity(double y, double t) const {
    const double s = y - y0, pi = std::numbers::pi;
    double u = U * s / L;
    for (int n = 1; n <= 10000; ++n) {
      const double bound = 2.0 * U / (n * pi) * std::exp(-n * n * pi * pi * nu * t / (L * L));
      u += (n % 2 == 0 ? bound : -bound) * std::sin(n * pi * s / L);
      if (bound < 1e-12 * U) break;
    }
    return u;
  }
};

// An inviscid drop, at t = 0 a circle of radius R with the velocity (-A0 x, A0 y) about its centre
// (Monaghan 1994, J. Comput. Phys. 110): it stays an ellipse with semi-axes a (along x) and b = R^2/a
// (its area is kept), in the linear flow u = (f x, -f y), f = a'/a. With the pressure
// p0 (1 - x^2/a^2 - y^2/b^2), zero on the surface, Euler's equation along each axis gives
// f' + f^2 = 2 p0/(rho a^2) and -f' + f^2 = 2 p0/(rho b^2); p0 eliminated,
//   f' = f^2 (b^2 - a^2) / (a^2 + b^2),  a' = f a,  a(0) = R, f(0) = -A0,
// integrated here by the classical Runge-Kutta method in steps of at most 1e-3 / A0 (its error
// ~ 1e-12). At t = 0, p0 = rho A0^2 R^2 / 2.
struct EllipticalDrop {
  double A0;
  // a/R and b/R at time t >= 0.
  std::array<double, 2> semi_axes(double t) const {
    const auto rate = [](double a, double f) {
      const double b = 1.0 / a;
      return std::array<double, 2>{f * a, f * f * (b * b - a * a) / (a * a + b * b)};
    };
    const int steps = static_cast<int>(std::ceil(std::abs(A0) * t / 1e-3)) + 1;
    const double h = t / steps;
    double a = 1.0, f = -A0;
    for (int k = 0; k < steps; ++k) {
      const auto k1 = rate(a, f);
      const auto k2 = rate(a + 0.5 * h * k1[0], f + 0.5 * h * k1[1]);
      const auto k3 = rate(a + 0.5 * h * k2[0], f + 0.5 * h * k2[1]);
      const auto k4 = rate(a + h * k3[0], f + h * k3[1]);
      a += h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]);
      f += h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]);
    }
    return {a, 1.0 / a};
  }
};

}  // namespace sph
