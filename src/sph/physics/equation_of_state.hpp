#pragma once
// Tait equation of state (3): P = B [(rho/rho0)^gamma - 1] + P_b, B = c0^2 rho0 / gamma,
// c^2 = dP/drho = c0^2 (rho/rho0)^(gamma-1). The background pressure P_b (beyond the paper; 0 for
// a free surface, which must sit at P = 0) keeps a confined flow out of negative pressure, where
// particles clump (the tensile instability): only gradients of P move a confined fluid.
// A whole gamma (7 in every built-in scene) takes multiplications instead of std::pow: the
// pressure and the sound speed are computed for every particle at every evaluation.

#include <cmath>

#include "sph/physics/integer_power.hpp"

namespace sph {

struct TaitEquationOfState {
  double rho0 = 1000.0;  // reference density [kg/m^3]
  double c0 = 20.0;      // speed of sound at rho0 [m/s]
  double gamma = 7.0;    // polytropic exponent, 1..7
  double background = 0.0;  // P_b [Pa]

  double B() const { return c0 * c0 * rho0 / gamma; }
  double pressure(double rho) const { return B() * (power(rho / rho0, gamma) - 1.0) + background; }
  double sound_speed(double rho) const { return c0 * std::sqrt(power(rho / rho0, gamma - 1.0)); }
  // The density at which the EOS gives pressure p (its inverse), for hydrostatic initial states.
  double density(double p) const { return rho0 * std::pow(1.0 + (p - background) / B(), 1.0 / gamma); }

 private:
  static double power(double x, double exponent) {
    const int whole = static_cast<int>(exponent);
    return whole == exponent ? integer_power(x, whole) : std::pow(x, exponent);
  }
};

}  // namespace sph
