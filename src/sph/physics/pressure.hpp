#pragma once
// Pressure of every particle from its density by the Tait equation (3), once per particle per
// evaluation (never per pair).

#include "sph/physics/equation_of_state.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

class PressurePass final : public Pass {
 public:
  explicit PressurePass(TaitEquationOfState eos) : eos_(eos) {}
  std::string_view name() const override { return "tait_pressure"; }
  bool reads_neighbours() const override { return false; }
  void run(ParticleStore& s, const NeighbourList&) override {
    parallel_for_particles(s.size(), [&](std::size_t i) { s.p[i] = eos_.pressure(s.rho[i]); });
  }

 private:
  TaitEquationOfState eos_;
};

}  // namespace sph
