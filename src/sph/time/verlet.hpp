#pragma once
// Position Verlet (36), drift-kick-drift, with one evaluation of the rates per step at the midpoint:
//   x^{n+1/2} = x^n + dt/2 v^n
//   v^{n+1}   = v^n + dt a(x^{n+1/2})
//   x^{n+1}   = x^{n+1/2} + dt/2 v^{n+1}
//   rho^{n+1} = rho^n + dt Drho^{n+1/2}
// The paper prints v^1 = v^0 + 1/2 dt f1(x^{1/2}): with the 1/2 the kick would be half the force
// (the scheme would not even be consistent); the full dt is the symplectic position Verlet, second
// order (tests/time/integrators_test.cpp measures both). The paper's density update evaluates
// Drho at x^0 and x^1, which needs a second neighbour search per step; we evaluate it once, at
// the midpoint, which is second order too. The midpoint rates need v and rho at t^{n+1/2}:
// v^n + dt/2 a^{n-1/2} and rho^n + dt/2 Drho^{n-1/2}, from the previous step's rates.

#include "sph/time/integrator.hpp"

namespace sph {

class Verlet final : public Integrator {
 public:
  explicit Verlet(DensityIntegration density = {}) : density_(density) {}
  std::string_view name() const override { return "verlet"; }
  void enable_fields(ParticleStore& store) const override;
  double evaluation_point() const override { return 0.5; }
  void predict(ParticleStore& store, double dt) override;
  void correct(ParticleStore& store, double dt) override;

 private:
  DensityIntegration density_;
};

}  // namespace sph
