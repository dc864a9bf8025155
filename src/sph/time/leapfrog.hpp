#pragma once
// Leapfrog (19) in the form of its source (Liu & Liu 2003, sec. 4.5): velocity and density live at
// half steps,
//   v^{n+1/2} = v^{n-1/2} + dt_bar a^n,   rho^{n+1/2} = rho^{n-1/2} + dt_bar Drho^n,
//   x^{n+1}   = x^n + dt v^{n+1/2},
// with dt_bar = (dt_{n-1} + dt_n)/2 for a variable step (dt_{-1} = 0 starts it: v^{1/2} = v^0 + dt/2 a^0).
// The rates at t^n need v^n and rho^n, taken as v^{n-1/2} + dt_{n-1}/2 a^{n-1} (likewise rho).
// The paper prints rho^{n+1} = rho^n + dt Drho(v^n, x^n), a forward Euler step that would make the
// density first order; the staggered density keeps the scheme second order.

#include "sph/time/integrator.hpp"

namespace sph {

class Leapfrog final : public Integrator {
 public:
  explicit Leapfrog(DensityIntegration density = {}) : density_(density) {}
  std::string_view name() const override { return "leapfrog"; }
  void enable_fields(ParticleStore& store) const override;
  double evaluation_point() const override { return 0.0; }
  void predict(ParticleStore& store, double dt) override;
  void correct(ParticleStore& store, double dt) override;

 private:
  DensityIntegration density_;
  bool started_ = false;
  double previous_dt_ = 0.0;
};

}  // namespace sph
