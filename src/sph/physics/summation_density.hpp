#pragma once
// Density by summation (18): rho_i = sum_j m_j W_ij, the particle itself included. Wall particles
// keep at least rho0, as with continuity (see time/integrator.hpp): a wall's deficit at a free
// surface would otherwise pull fluid in.

#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

template <class Kernel>
class SummationDensityPass final : public Pass {
 public:
  SummationDensityPass(Kernel kernel, double wall_floor) : kernel_(kernel), wall_floor_(wall_floor) {}
  std::string_view name() const override { return "summation_density"; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    parallel_for_particles(s.size(), [&](std::size_t i) {
      double rho = s.m[i] * kernel_.W(0.0, s.h[i]);
      for_each_neighbour(s, list, i, [&](const PairGeometry& g) { rho += s.m[g.j] * kernel_.W(g.r(), g.h); });
      s.rho[i] = s.kind[i] == ParticleKind::fluid || rho >= wall_floor_ ? rho : wall_floor_;
    });
  }

 private:
  Kernel kernel_;
  double wall_floor_;
};

}  // namespace sph
