#pragma once
// Density by summation (18): rho_i = sum_j m_j W_ij, the particle itself included, with W_ij from
// the pair table. Wall particles keep at least rho0, as with continuity (see time/integrator.hpp):
// a wall's deficit at a free surface would otherwise pull fluid in.

#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

template <class Kernel>
class SummationDensityPass final : public Pass {
 public:
  SummationDensityPass(Kernel kernel, const PairTable& table, double wall_floor)
      : kernel_(kernel), table_(table), wall_floor_(wall_floor) {}
  std::string_view name() const override { return "summation_density"; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    parallel_for_particles(s.size(), [&](std::size_t i) {
      double rho = s.m[i] * kernel_.W(0.0, s.h[i]);
      const std::size_t end = list.offsets[i + 1];
      for (std::size_t k = list.offsets[i]; k < end; ++k) rho += s.m[list.indices[k]] * table_.W[k];
      s.rho[i] = s.kind[i] == ParticleKind::fluid || rho >= wall_floor_ ? rho : wall_floor_;
    });
  }

 private:
  Kernel kernel_;
  const PairTable& table_;
  double wall_floor_;
};

}  // namespace sph
