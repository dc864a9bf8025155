#pragma once
// The kernel gradient factor (dW/dr)/r of every pair of the current neighbour list, computed once
// per evaluation and read by every later pass: the rates and the momentum pass need the same
// values, and evaluating the kernel (an exp for the Gaussian) is the costliest part of a pair.
// Each unordered pair is evaluated once: the entry (i, j) with j < i is copied from (j, i), found
// by binary search in j's sorted list, which also makes the table exactly symmetric.

#include <algorithm>
#include <vector>

#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

struct KernelTable {
  std::vector<double> grad_factor;  // by pair, in the list's order
};

template <class Kernel>
class KernelGradientPass final : public Pass {
 public:
  KernelGradientPass(Kernel kernel, KernelTable& table) : kernel_(kernel), table_(table) {}
  std::string_view name() const override { return "kernel_gradients"; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    std::vector<double>& F = table_.grad_factor;
    F.resize(list.pair_count());
    parallel_for_particles(s.size(), [&](std::size_t i) {
      for_each_neighbour(s, list, i, [&](const PairGeometry& g) {
        if (g.j > i) F[g.pair] = kernel_.grad_factor(g.r(), g.h);
      });
    });
    parallel_for_particles(s.size(), [&](std::size_t i) {
      const auto own = list.of(i);
      for (std::size_t k = 0; k < own.size() && own[k] < i; ++k) {
        const std::uint32_t j = own[k];
        const auto theirs = list.of(j);
        const auto at = std::lower_bound(theirs.begin(), theirs.end(), static_cast<std::uint32_t>(i));
        F[list.offsets[i] + k] = F[list.offsets[j] + static_cast<std::size_t>(at - theirs.begin())];
      }
    });
  }

 private:
  Kernel kernel_;
  KernelTable& table_;
};

}  // namespace sph
