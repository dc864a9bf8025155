// The boundary particles' lists from the fluid's must be the lists that a search of every particle
// gives once their boundary pairs are dropped: the same neighbours in the same order, so that every
// pass sums the same terms in the same order.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "sph/neighbours/linked_cells.hpp"
#include "sph/neighbours/quadtree.hpp"
#include "sph/solver/boundary_lists.hpp"

namespace sph {
namespace {

// Fluid over a floor and a wall of boundary particles, with outlet and buffer particles among
// them and a scatter of each kind in the fluid; h varies, as after splitting.
ParticleStore mixed_store(unsigned seed) {
  ParticleStore s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const ParticleKind boundaries[] = {ParticleKind::wall, ParticleKind::outlet, ParticleKind::buffer};
  for (int k = 0; k < 3000; ++k) {
    Particle p;
    p.x = u(rng);
    p.y = u(rng);
    p.h = u(rng) < 0.2 ? 0.006 : 0.012;
    const bool in_floor_or_wall = p.y < 0.1 || p.x > 0.9;
    if (in_floor_or_wall || u(rng) < 0.05) p.kind = boundaries[static_cast<int>(3 * u(rng))];
    s.add(p);
  }
  return s;
}

template <class Search>
void expect_the_lists_of_a_full_search(unsigned seed) {
  ParticleStore s = mixed_store(seed);
  ASSERT_GT(s.count(ParticleKind::fluid), 1000u);
  ASSERT_GT(s.size() - s.count(ParticleKind::fluid), 500u);
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Search search;
    NeighbourList full, from_fluid;
    search.build(SearchInput{s.x, s.y, s.h, 2.0}, full);
    drop_boundary_pairs(s, full);
    BoundaryLists boundary_lists;
    search.build(SearchInput{s.x, s.y, s.h, 2.0, boundary_lists.fluid(s)}, from_fluid);
    boundary_lists.complete(s, from_fluid);
    EXPECT_TRUE(from_fluid.listed.empty());
    EXPECT_GT(from_fluid.pair_count(), 0u);
    EXPECT_TRUE(full == from_fluid) << threads << " threads";
    // A second completion reuses the buffers and gives the same lists.
    search.build(SearchInput{s.x, s.y, s.h, 2.0, boundary_lists.fluid(s)}, from_fluid);
    boundary_lists.complete(s, from_fluid);
    EXPECT_TRUE(full == from_fluid) << threads << " threads, again";
  }
}

TEST(BoundaryLists, AreTheListsOfAFullSearchWithTheBoundaryPairsDropped) {
  expect_the_lists_of_a_full_search<LinkedCellSearch>(1);
  expect_the_lists_of_a_full_search<QuadtreeSearch>(2);
}

}  // namespace
}  // namespace sph
