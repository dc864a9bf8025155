#pragma once
// Density by summation (18), rho_i = sum_j m_j W_ij (the particle itself included), and the
// Shepard filter that reinitialises an integrated density with the normalised sum.
//
// (18) is exact only where a particle's kernel is full of neighbours. At a free surface it misses
// up to half of them, underestimates the density by as much, and the Tait pressure pulls the
// surface apart; a normalised summation (divided by the Shepard sum sum_j V_j W_ij) cannot replace
// it, because with V_j = m_j / rho_j it returns the old densities whatever the particles do (a
// uniform compression leaves it unchanged). So (18) is for flows without a free surface
// (kernel_sum() lets the solver refuse it elsewhere), and a free-surface flow integrates (17) and
// may reinitialise it every N steps with the filter (Colagrossi & Landrini 2003, the Shepard
// filter of SPHysics and DualSPHysics 3, which apply it every 30 steps):
//   rho_i <- sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij,   self included, fluid neighbours only.
// The dynamic boundary particles' densities carry the wall's pressure and are left out of it;
// walls keep at least rho0, as with continuity (see time/scheme.hpp).

#include <cmath>
#include <vector>

#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

template <class Kernel>
class SummationDensityPass final : public Pass {
 public:
  static constexpr PairColumns kColumns{.W = true};

  SummationDensityPass(Kernel kernel, const PairGeometry& pairs, double wall_floor)
      : kernel_(kernel), pairs_(pairs), wall_floor_(wall_floor) {}
  std::string_view name() const override { return "summation_density"; }
  PairColumns columns() const override { return kColumns; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    parallel_for_pairs(s.size(), list, [&](std::size_t i) {
      double rho = s.m[i] * kernel_.W(0.0, s.h[i]);
      for_each_pair(pairs_, list, i, kColumns, [&](const Pair& p) { rho += s.m[p.j] * p.W; });
      s.rho[i] = s.kind[i] == ParticleKind::fluid || rho >= wall_floor_ ? rho : wall_floor_;
    });
  }

 private:
  Kernel kernel_;
  const PairGeometry& pairs_;
  double wall_floor_;
};

// The Shepard sum sum_j V_j W_ij of particle i over all its neighbours and itself (1 where the
// kernel is full, about 1/2 at a free surface).
template <class Kernel>
double kernel_sum(const Kernel& kernel, const ParticleStore& s, const NeighbourList& list, const PairGeometry& pairs,
                  std::size_t i) {
  double sum = s.m[i] / s.rho[i] * kernel.W(0.0, s.h[i]);
  for_each_pair(pairs, list, i, {.W = true}, [&](const Pair& p) { sum += s.m[p.j] / s.rho[p.j] * p.W; });
  return sum;
}

template <class Kernel>
class ShepardFilterPass final : public Pass {
 public:
  ShepardFilterPass(Kernel kernel, const PairGeometry& pairs) : kernel_(kernel), pairs_(pairs) {}
  std::string_view name() const override { return "shepard_filter"; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    const std::size_t n = s.size();
    filtered_.resize(n);
    parallel_for_pairs(n, list, [&](std::size_t i) {
      if (s.kind[i] != ParticleKind::fluid) {
        filtered_[i] = s.rho[i];
        return;
      }
      const double self = s.m[i] * kernel_.W(0.0, s.h[i]);
      double mass = self, volume = self / s.rho[i];
      // W from the pair here, not a stored column: the filter runs every few steps, the search every step.
      for_each_pair(pairs_, list, i, {}, [&](const Pair& p) {
        if (s.kind[p.j] != ParticleKind::fluid) return;
        const double w = s.m[p.j] * kernel_.W(std::sqrt(p.r2()), 0.5 * (s.h[i] + s.h[p.j]));
        mass += w;
        volume += w / s.rho[p.j];
      });
      filtered_[i] = mass / volume;
    });
    // Leapfrog integrates the half-step density: it takes the same correction.
    const bool staggered = s.enabled(OptionalField::staggered);
    parallel_for_particles(n, [&](std::size_t i) {
      if (staggered) s.rho_half[i] += filtered_[i] - s.rho[i];
      s.rho[i] = filtered_[i];
    });
  }

 private:
  Kernel kernel_;
  const PairGeometry& pairs_;
  std::vector<double> filtered_;
};

}  // namespace sph
