// Every backend must return exactly the brute-force neighbour set (STYLE: one typed suite, the
// reference in src/ beside the backends).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph/neighbours/brute_force.hpp"
#include "sph/neighbours/linked_cells.hpp"
#include "sph/neighbours/quadtree.hpp"

namespace sph {
namespace {

struct Cloud {
  std::vector<double> x, y, h;
  void add(double xi, double yi, double hi) {
    x.push_back(xi);
    y.push_back(yi);
    h.push_back(hi);
  }
  SearchInput input(double support) const { return {x, y, h, support}; }
};

Cloud lattice(int nx, int ny, double dp, double h, double x0 = 0.0, double y0 = 0.0) {
  Cloud c;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) c.add(x0 + (i + 0.5) * dp, y0 + (j + 0.5) * dp, h);
  return c;
}

Cloud random_cloud(std::size_t n, double size, double h, unsigned seed) {
  Cloud c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, size);
  for (std::size_t k = 0; k < n; ++k) c.add(u(rng), u(rng), h);
  return c;
}

// Three tight Gaussian blobs and a sparse background.
Cloud clustered_cloud(unsigned seed) {
  Cloud c;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 0.02);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double centres[3][2] = {{0.2, 0.3}, {0.7, 0.7}, {0.5, 0.1}};
  for (const auto& ctr : centres)
    for (int k = 0; k < 600; ++k) c.add(ctr[0] + g(rng), ctr[1] + g(rng), 0.01);
  for (int k = 0; k < 200; ++k) c.add(u(rng), u(rng), 0.01);
  return c;
}

// Left half at spacing dp and h, right half refined as by splitting: spacing dp/2 and h/2.
Cloud half_refined(int n, double dp, double h) {
  Cloud c = lattice(n / 2, n, dp, h);
  Cloud fine = lattice(n, 2 * n, dp / 2, h / 2, (n / 2) * dp, 0.0);
  for (std::size_t k = 0; k < fine.x.size(); ++k) c.add(fine.x[k], fine.y[k], fine.h[k]);
  return c;
}

template <class Backend>
class NeighbourBackendTest : public ::testing::Test {
 protected:
  // Compares the backend with brute force and checks the list's own invariants.
  void expect_matches_brute_force(const Cloud& cloud, double support) {
    const SearchInput in = cloud.input(support);
    NeighbourList expected, got;
    BruteForceSearch reference;
    reference.build(in, expected);
    backend.build(in, got);
    ASSERT_EQ(got.size(), cloud.x.size());
    ASSERT_EQ(got.offsets, expected.offsets);
    ASSERT_EQ(got.indices, expected.indices);
    for (std::size_t i = 0; i < got.size(); ++i) {
      const auto list = got.of(i);
      for (std::size_t k = 0; k < list.size(); ++k) {
        ASSERT_NE(list[k], i) << "self in list of " << i;
        if (k > 0) {
          ASSERT_LT(list[k - 1], list[k]) << "list of " << i << " not sorted";
        }
      }
    }
  }
  Backend backend;
};

using Backends = ::testing::Types<LinkedCellSearch, QuadtreeSearch>;
TYPED_TEST_SUITE(NeighbourBackendTest, Backends);

TYPED_TEST(NeighbourBackendTest, UniformLattice) {
  const double dp = 0.01;
  this->expect_matches_brute_force(lattice(40, 30, dp, 1.3 * dp), 2.0);
  this->expect_matches_brute_force(lattice(40, 30, dp, 1.3 * dp), 3.0);
}

TYPED_TEST(NeighbourBackendTest, RandomPositions) {
  this->expect_matches_brute_force(random_cloud(2000, 1.0, 0.015, 7), 2.0);
}

TYPED_TEST(NeighbourBackendTest, ClusteredDistribution) {
  this->expect_matches_brute_force(clustered_cloud(3), 2.0);
}

TYPED_TEST(NeighbourBackendTest, HalfRefinedMixedSmoothingLengths) {
  const double dp = 0.01;
  this->expect_matches_brute_force(half_refined(30, dp, 1.3 * dp), 2.0);
}

TYPED_TEST(NeighbourBackendTest, RandomMixedSmoothingLengths) {
  Cloud c = random_cloud(1500, 1.0, 0.0, 11);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.005, 0.04);
  for (double& h : c.h) h = u(rng);
  this->expect_matches_brute_force(c, 2.0);
}

// Particles exactly on cell faces, and pairs exactly at the cutoff (excluded: r < cutoff).
TYPED_TEST(NeighbourBackendTest, ParticlesOnCellBoundaries) {
  const double h = 0.5, support = 2.0;  // cutoff = cell size = 1
  Cloud c;
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 8; ++i) c.add(i * 1.0, j * 1.0, h);
  this->expect_matches_brute_force(c, support);
  NeighbourList list;
  this->backend.build(c.input(support), list);
  EXPECT_EQ(list.pair_count(), 0u) << "pairs at exactly r = cutoff must not be neighbours";
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 8; ++i) c.add(i * 1.0 + 0.5, j * 1.0, h);
  this->expect_matches_brute_force(c, support);
}

TYPED_TEST(NeighbourBackendTest, ZeroAndOneParticle) {
  Cloud none;
  NeighbourList list;
  this->backend.build(none.input(2.0), list);
  EXPECT_EQ(list.size(), 0u);
  EXPECT_EQ(list.pair_count(), 0u);
  Cloud one;
  one.add(3.0, -2.0, 0.1);
  this->backend.build(one.input(2.0), list);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list.pair_count(), 0u);
}

TYPED_TEST(NeighbourBackendTest, CoincidentParticles) {
  Cloud c;
  for (int k = 0; k < 100; ++k) c.add(0.25, 0.25, 0.1);
  c.add(0.3, 0.25, 0.1);
  this->expect_matches_brute_force(c, 2.0);
}

TYPED_TEST(NeighbourBackendTest, TwoParticlesVeryFarApart) {
  Cloud c;
  c.add(-1e12, -1e12, 1e-3);
  c.add(1e12, 1e12, 1e-3);
  this->expect_matches_brute_force(c, 2.0);
}

TYPED_TEST(NeighbourBackendTest, ClusterWithDistantOutlier) {
  Cloud c = lattice(30, 30, 0.01, 0.013);
  c.add(1e9, 1e9, 0.013);
  this->expect_matches_brute_force(c, 2.0);
}

TYPED_TEST(NeighbourBackendTest, RefusesNonFinitePositionAndBadSmoothingLength) {
  Cloud c = lattice(4, 4, 0.1, 0.13);
  c.x[5] = std::nan("");
  NeighbourList list;
  try {
    this->backend.build(c.input(2.0), list);
    FAIL() << "NaN position accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("particle 5"), std::string::npos) << e.what();
  }
  c.x[5] = 0.0;
  c.h[2] = 0.0;
  EXPECT_THROW(this->backend.build(c.input(2.0), list), std::invalid_argument);
}

// Rebuilding with the same particles gives the same list (and reuses the buffers).
TYPED_TEST(NeighbourBackendTest, RebuildIsIdentical) {
  const Cloud c = random_cloud(3000, 1.0, 0.012, 2);
  NeighbourList first, second;
  this->backend.build(c.input(2.0), first);
  this->backend.build(c.input(2.0), second);
  EXPECT_EQ(first.indices, second.indices);
  const auto* data = second.indices.data();
  this->backend.build(c.input(2.0), second);
  EXPECT_EQ(data, second.indices.data()) << "a rebuild at the same size reallocated the list";
}

TEST(LinkedCells, HugeBoxDoesNotAllocateHugeGrid) {
  Cloud c;
  c.add(-1e12, 0.0, 1e-3);
  c.add(1e12, 1e12, 1e-3);
  LinkedCellSearch search;
  NeighbourList list;
  search.build(c.input(2.0), list);
  EXPECT_LE(search.grid().cell_count(), CellGrid::max_cells(2));
  EXPECT_EQ(search.grid().cell_start().size(), search.grid().cell_count() + 1);
}

TEST(LinkedCells, GridIsSupportSizedForAnOrdinaryBox) {
  const Cloud c = lattice(100, 50, 0.01, 0.013);
  LinkedCellSearch search;
  NeighbourList list;
  search.build(c.input(2.0), list);
  EXPECT_DOUBLE_EQ(search.grid().cell_size(), 0.026);
  EXPECT_LE(search.grid().cell_count(), CellGrid::max_cells(c.x.size()));
}

TEST(Quadtree, TwoFarParticlesMakeOneNode) {
  Cloud c;
  c.add(-1e12, 0.0, 1e-3);
  c.add(1e12, 1e12, 1e-3);
  QuadtreeSearch search;
  NeighbourList list;
  search.build(c.input(2.0), list);
  EXPECT_EQ(search.node_count(), 1u);
}

TEST(Quadtree, NodeCountStaysLinearInParticles) {
  const Cloud c = clustered_cloud(9);
  QuadtreeSearch search;
  NeighbourList list;
  search.build(c.input(2.0), list);
  EXPECT_LE(search.node_count(), 2 * c.x.size());
}

// Interior particles of a lattice with h = 1.3 dp, support 2h (2.6 dp) have the 20 neighbours
// of a disc of radius 2.6 dp: rings at r^2 = 1, 2, 4, 5 (x8), which gives 4+4+4+8 = 20, and
// r^2 = 8 (4 more at 2.83 dp) lies outside.
TEST(NeighbourCount, InteriorLatticeParticleHasTwentyNeighbours) {
  const Cloud c = lattice(21, 21, 1.0, 1.3);
  LinkedCellSearch search;
  NeighbourList list;
  search.build(c.input(2.0), list);
  EXPECT_EQ(list.of(10 * 21 + 10).size(), 20u);
}

}  // namespace
}  // namespace sph
