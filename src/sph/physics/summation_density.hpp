#pragma once
// Density by summation (18): rho_i = sum_j m_j W_ij, the particle itself included.

#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

template <class Kernel>
class SummationDensityPass final : public Pass {
 public:
  explicit SummationDensityPass(Kernel kernel) : kernel_(kernel) {}
  std::string_view name() const override { return "summation_density"; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    parallel_for_particles(s.size(), [&](std::size_t i) {
      double rho = s.m[i] * kernel_.W(0.0, s.h[i]);
      for_each_neighbour(s, list, i, [&](const PairGeometry& g) { rho += s.m[g.j] * kernel_.W(g.r, g.h); });
      s.rho[i] = rho;
    });
  }

 private:
  Kernel kernel_;
};

}  // namespace sph
