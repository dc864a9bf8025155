#pragma once
// The momentum equation (16) for fluid particles, dv_i/dt = sum of the enabled pair terms + g,
// in one traversal of the pairs. The terms (physics/terms/) are template arguments, summed in
// their order into one accumulator; wall particles do not move: their acceleration is zero.

#include <string>
#include <tuple>

#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"
#include "sph/physics/terms/term.hpp"

namespace sph {

template <class... Terms>
class MomentumPass final : public Pass {
  static_assert(sizeof...(Terms) > 0);
  static constexpr PairColumns kColumns = (Terms::columns | ... | PairColumns{});

 public:
  MomentumPass(const PairGeometry& pairs, Vec2 gravity, Terms... terms)
      : pairs_(pairs), gravity_(gravity), terms_(std::move(terms)...), name_(pass_name<Terms...>("momentum")) {}
  std::string_view name() const override { return name_; }
  PairColumns columns() const override { return kColumns; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    const std::size_t n = s.size();
    std::apply([&](auto&... term) { (term.resize(n), ...); }, terms_);
    parallel_for_particles(n, [&](std::size_t i) { std::apply([&](auto&... term) { (term.prepare(s, i), ...); }, terms_); });
    parallel_for_pairs(n, list, [&](std::size_t i) {
      if (s.kind[i] != ParticleKind::fluid) {
        s.ax[i] = s.ay[i] = 0.0;
        return;
      }
      Vec2 a;
      for_each_pair(pairs_, list, i, kColumns, [&](const Pair& p) {
        std::apply([&](const auto&... term) { (term.add(s, p, a), ...); }, terms_);
      });
      s.ax[i] = a.x + gravity_.x;
      s.ay[i] = a.y + gravity_.y;
    });
  }

 private:
  const PairGeometry& pairs_;
  Vec2 gravity_;
  std::tuple<Terms...> terms_;
  std::string name_;
};

}  // namespace sph
