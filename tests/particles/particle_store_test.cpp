#include "sph/particles/particle_store.hpp"
#include "sph/particles/particle_transfer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

namespace sph {
namespace {

// A store whose every field encodes the particle's original position k, so that any mix-up
// between fields shows.
ParticleStore make_store(std::size_t n) {
  ParticleStore s;
  s.enable(OptionalField::acceleration);
  s.enable(OptionalField::strain_rate);
  std::vector<Particle> ps(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double v = static_cast<double>(k);
    ps[k] = Particle{v, v + 0.1, v + 0.2, v + 0.3, v + 0.4, v + 0.5, v + 0.6, v + 0.7,
                     static_cast<ParticleKind>(k % 3), static_cast<std::uint8_t>(k % 5)};
  }
  s.add(ps);
  for (std::size_t k = 0; k < n; ++k) {
    s.ax[k] = static_cast<double>(k) + 0.8;
    s.eps_xy[k] = static_cast<double>(k) + 0.9;
  }
  return s;
}

// Checks that index i of the store holds original particle k in every field.
void expect_particle(const ParticleStore& s, std::size_t i, std::size_t k) {
  const double v = static_cast<double>(k);
  EXPECT_EQ(s.x[i], v);
  EXPECT_EQ(s.y[i], v + 0.1);
  EXPECT_EQ(s.vx[i], v + 0.2);
  EXPECT_EQ(s.vy[i], v + 0.3);
  EXPECT_EQ(s.rho[i], v + 0.4);
  EXPECT_EQ(s.p[i], v + 0.5);
  EXPECT_EQ(s.m[i], v + 0.6);
  EXPECT_EQ(s.h[i], v + 0.7);
  EXPECT_EQ(s.kind[i], static_cast<ParticleKind>(k % 3));
  EXPECT_EQ(s.level[i], k % 5);
  EXPECT_EQ(s.id[i], k);
  EXPECT_EQ(s.ax[i], v + 0.8);
  EXPECT_EQ(s.eps_xy[i], v + 0.9);
}

TEST(ParticleStore, AddAssignsUniqueIdsAndSizesAllFields) {
  ParticleStore s = make_store(100);
  EXPECT_EQ(s.size(), 100u);
  s.for_each_field([&](std::string_view name, const auto& values) { EXPECT_EQ(values.size(), 100u) << name; });
  EXPECT_TRUE(s.eps_xx.size() == 100 && s.drho_dt.empty());  // disabled fields stay empty
  for (std::size_t i = 0; i < 100; ++i) expect_particle(s, i, i);
}

TEST(ParticleStore, RemoveCompactsAndKeepsSurvivorOrder) {
  ParticleStore s = make_store(50);
  std::vector<std::uint8_t> flag(50, 0);
  for (std::size_t k = 0; k < 50; k += 3) flag[k] = 1;
  const std::size_t removed = s.remove_if_flagged(flag);
  EXPECT_EQ(removed, 17u);
  ASSERT_EQ(s.size(), 33u);
  std::size_t i = 0;
  for (std::size_t k = 0; k < 50; ++k)
    if (!flag[k]) expect_particle(s, i++, k);
  s.for_each_field([&](std::string_view name, const auto& values) { EXPECT_EQ(values.size(), 33u) << name; });
}

TEST(ParticleStore, IdsStayUniqueAfterRemoveAndAdd) {
  ParticleStore s = make_store(20);
  std::vector<std::uint8_t> flag(20, 0);
  flag[19] = flag[5] = 1;
  s.remove_if_flagged(flag);
  s.add(Particle{});
  s.add(Particle{});
  std::set<std::uint64_t> ids(s.id.begin(), s.id.end());
  EXPECT_EQ(ids.size(), s.size());
  EXPECT_EQ(ids.count(19), 0u);  // a removed particle's id is never reused
}

TEST(ParticleStore, ReorderMovesAllFieldsTogetherAndInverseRestores) {
  const std::size_t n = 1000;
  ParticleStore s = make_store(n);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(42));
  s.reorder(order);
  for (std::size_t i = 0; i < n; ++i) expect_particle(s, i, order[i]);

  std::vector<std::uint32_t> inverse(n);
  for (std::size_t i = 0; i < n; ++i) inverse[order[i]] = static_cast<std::uint32_t>(i);
  s.reorder(inverse);
  const ParticleStore original = make_store(n);
  s.for_each_field([&](std::string_view name, const auto& values) {
    original.for_each_field([&](std::string_view other, const auto& expected) {
      if constexpr (std::is_same_v<decltype(values), decltype(expected)>) {
        if (name == other) {
          EXPECT_TRUE(values == expected) << name;
        }
      }
    });
  });
}

TEST(ParticleStore, EnableLateZeroFillsForExistingParticles) {
  ParticleStore s = make_store(10);
  s.enable(OptionalField::density_rate);
  ASSERT_EQ(s.drho_dt.size(), 10u);
  EXPECT_TRUE(std::all_of(s.drho_dt.begin(), s.drho_dt.end(), [](double v) { return v == 0.0; }));
}

TEST(ParticleStore, RejectsMismatchedSizes) {
  ParticleStore s = make_store(10);
  std::vector<std::uint8_t> flag(9, 0);
  EXPECT_THROW(s.remove_if_flagged(flag), std::invalid_argument);
  std::vector<std::uint32_t> order(11, 0);
  EXPECT_THROW(s.reorder(order), std::invalid_argument);
}

TEST(ParticleStore, CountsByKind) {
  ParticleStore s = make_store(30);
  EXPECT_EQ(s.count(ParticleKind::fluid), 10u);
  EXPECT_EQ(s.count(ParticleKind::wall), 10u);
  EXPECT_EQ(s.count(ParticleKind::outlet), 10u);
}

}  // namespace
}  // namespace sph

namespace sph {
namespace {

// Packs carry every field and the ids, in the order asked; several packs end to end read back as
// one; written over a store's slots they replace exactly those; a pack cut short is refused.
TEST(ParticleTransfer, PacksCarryEveryFieldInTheOrderAsked) {
  const ParticleStore source = make_store(10);
  std::vector<std::byte> bytes;
  const std::vector<std::uint32_t> first = {7, 2, 9}, second = {0, 5};
  pack_particles(source, first, bytes);
  pack_particles(source, second, bytes);
  ParticleStore target;
  enable_fields_of(source, target);
  EXPECT_EQ(append_packed(target, bytes), 5u);
  ASSERT_EQ(target.size(), 5u);
  const std::size_t expected[] = {7, 2, 9, 0, 5};
  for (std::size_t i = 0; i < 5; ++i) expect_particle(target, i, expected[i]);

  ParticleStore over = make_store(6);
  std::vector<std::byte> two;
  pack_particles(source, second, two);
  EXPECT_EQ(overwrite_packed(over, two, 3), 2u);
  for (std::size_t i = 0; i < 6; ++i) expect_particle(over, i, i == 3 ? 0 : i == 4 ? 5 : i);
  EXPECT_THROW(overwrite_packed(over, two, 5), std::invalid_argument);  // 2 particles from slot 5 of 6

  bytes.resize(bytes.size() - 3);
  ParticleStore cut;
  enable_fields_of(source, cut);
  EXPECT_THROW(append_packed(cut, bytes), std::invalid_argument);
}

}  // namespace
}  // namespace sph
