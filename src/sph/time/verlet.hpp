#pragma once
// Position Verlet (36), drift-kick-drift, with one neighbour search per step, at the midpoint;
// the density is drifted like the positions, in two halves around the kick:
//   x^{n+1/2}   = x^n + dt/2 v^n,                rho^{n+1/2} = rho^n + dt/2 Drho(x^{n+1/2}, v^n)
//   v^{n+1}     = v^n + dt a(x^{n+1/2}, rho^{n+1/2})
//   x^{n+1}     = x^{n+1/2} + dt/2 v^{n+1},      rho^{n+1}   = rho^{n+1/2} + dt/2 Drho(x^{n+1/2}, v^{n+1})
// The paper prints v^1 = v^0 + 1/2 dt f1(x^{1/2}): with the 1/2 the kick would be half the force
// (the scheme would not even be consistent); the full dt is the symplectic position Verlet, second
// order (tests/time/integrators_test.cpp measures both). The paper's density update evaluates
// Drho at x^0 and x^1, which needs a second neighbour search per step; both halves here use the
// midpoint's pair table, second order too. For the acoustic pair (rho, v) this is Stormer-Verlet:
// a sound wave keeps its energy. (Evaluating the rates once, at a midpoint state extrapolated from
// the previous step's rates, is Adams-Bashforth 2 for that pair: it amplifies every sound wave a
// little each step, and a tank at rest with no viscosity blew up within 2 s.) The viscous stress
// uses the strain rate of v^n: first order in its lag, and dissipative.

#include "sph/time/integrator.hpp"

namespace sph {

class Verlet final : public Integrator {
 public:
  explicit Verlet(DensityIntegration density = {}) : density_(density) {}
  std::string_view name() const override { return "verlet"; }
  void enable_fields(ParticleStore& store) const override;
  double evaluation_point() const override { return 0.5; }
  void predict(ParticleStore& store, double dt) override;
  void before_forces(ParticleStore& store, double dt) override;
  void correct(ParticleStore& store, double dt) override;
  bool drifts_density_after_kick() const override { return density_.enabled; }
  void after_kick(ParticleStore& store, double dt) override;

 private:
  void drift_density_half(ParticleStore& store, double dt) const;
  DensityIntegration density_;
};

}  // namespace sph
