#pragma once
// The velocity-gradient and density sums of one evaluation, in one traversal: the density rate
// (continuity (17) and density diffusion) and the strain rate under (16), whichever the scene
// enabled (physics/terms/). The density rate is stored once, from the sum of its terms.

#include <string>
#include <tuple>

#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"
#include "sph/physics/terms/term.hpp"

namespace sph {

template <class... Terms>
class RatesPass final : public Pass {
  static_assert(sizeof...(Terms) > 0, "a rates pass with nothing to compute");
  static constexpr bool kDensityRate = ((Terms::output == RateOutput::density_rate) || ...);
  static constexpr PairColumns kColumns = (Terms::columns | ... | PairColumns{});

 public:
  explicit RatesPass(const PairGeometry& pairs, Terms... terms)
      : pairs_(pairs), terms_(std::move(terms)...), name_(pass_name<Terms...>("rates")) {}
  std::string_view name() const override { return name_; }
  PairColumns columns() const override { return kColumns; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    const std::size_t n = s.size();
    std::apply([&](auto&... term) { (term.resize(n), ...); }, terms_);
    parallel_for_particles(n, [&](std::size_t i) { std::apply([&](auto&... term) { (term.prepare(s, i), ...); }, terms_); });
    parallel_for_pairs(n, list, [&](std::size_t i) {
      const bool boundary = s.kind[i] != ParticleKind::fluid;
      RateSums sum;
      for_each_pair(pairs_, list, i, kColumns, [&](const Pair& p) {
        std::apply([&](const auto&... term) { (term.add(s, p, boundary, sum), ...); }, terms_);
      });
      if constexpr (kDensityRate) s.drho_dt[i] = sum.drho;
      std::apply([&](const auto&... term) { (store(term, s, i, sum), ...); }, terms_);
    });
  }

 private:
  template <class Term>
  static void store(const Term&, ParticleStore& s, std::size_t i, const RateSums& sum) {
    if constexpr (Term::output == RateOutput::strain_rate) Term::store(s, i, sum);
  }

  const PairGeometry& pairs_;
  std::tuple<Terms...> terms_;
  std::string name_;
};

}  // namespace sph
