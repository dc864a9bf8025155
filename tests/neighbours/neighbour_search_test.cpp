// Every backend must return exactly the brute-force neighbour set (STYLE: one typed suite, the
// reference in src/ beside the backends).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "sph/neighbours/brute_force.hpp"
#include "sph/neighbours/gathered_particles.hpp"
#include "sph/neighbours/linked_cells.hpp"
#include "sph/neighbours/periodic_search.hpp"
#include "sph/neighbours/quadtree.hpp"
#include "support/allocation_counter.hpp"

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

// A jittered lattice split as the solver splits it (eta = alpha = 0.5): the left third stays at
// level 0, the middle third goes to level 1 (4 daughters each, h / 2), the right third to level 2
// (16 granddaughters, h / 4).
Cloud split_lattice(int n, double dp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Cloud c;
  const auto split = [&](double x, double y, double h, double spacing, int levels, const auto& self) -> void {
    if (levels == 0) {
      c.add(x, y, h);
      return;
    }
    const double a = 0.25 * spacing;  // eta = 0.5
    for (const double ox : {-a, a})
      for (const double oy : {-a, a}) self(x + ox, y + oy, 0.5 * h, 0.5 * spacing, levels - 1, self);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5 + u(rng)) * dp, y = (j + 0.5 + u(rng)) * dp;
      split(x, y, 1.3 * dp, dp, std::min(3 * i / n, 2), split);
    }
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
    ASSERT_TRUE(got == expected);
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

TYPED_TEST(NeighbourBackendTest, TwoLevelsOfSplitting) {
  this->expect_matches_brute_force(split_lattice(30, 0.01, 4), 2.0);
  this->expect_matches_brute_force(split_lattice(30, 0.01, 5), 3.0);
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
  EXPECT_TRUE(first == second);
  const auto* data = second.indices.data();
  this->backend.build(c.input(2.0), second);
  EXPECT_EQ(data, second.indices.data()) << "a rebuild at the same size reallocated the list";
}

// Lattices spaced at exactly the cutoff, at awkward scales and offsets: many pairs lie one
// rounding error inside or outside the cutoff, and binning them into cells rounds too. The grid
// once put such neighbours two cells apart and lost them.
TYPED_TEST(NeighbourBackendTest, LatticeSpacedAtTheCutoff) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double dp = std::exp(10.0 * u(rng) - 7.0);
    const double x0 = (u(rng) - 0.5) * std::exp(12.0 * u(rng) - 4.0);
    const double y0 = (u(rng) - 0.5) * std::exp(12.0 * u(rng) - 4.0);
    Cloud c;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 30; ++i) c.add(x0 + i * dp, y0 + j * dp, 0.5 * dp);  // cutoff = dp
    SCOPED_TRACE("dp = " + std::to_string(dp) + ", x0 = " + std::to_string(x0));
    this->expect_matches_brute_force(c, 2.0);
  }
}

// A store reordered by search_order() is laid out as the backend scans it: the next build visits
// it in index order and still finds the brute-force set.
TYPED_TEST(NeighbourBackendTest, SearchOrderLaysOutTheStore) {
  const Cloud c = random_cloud(3000, 1.0, 0.012, 8);
  NeighbourList list;
  this->backend.build(c.input(2.0), list);
  const auto order = this->backend.search_order();
  std::vector<std::uint32_t> sorted(order.begin(), order.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> identity(c.x.size());
  std::iota(identity.begin(), identity.end(), 0u);
  ASSERT_EQ(sorted, identity) << "search_order() is not a permutation";
  Cloud reordered;
  for (const std::uint32_t i : order) reordered.add(c.x[i], c.y[i], c.h[i]);
  this->backend.build(reordered.input(2.0), list);
  const auto again = this->backend.search_order();
  EXPECT_TRUE(std::equal(again.begin(), again.end(), identity.begin(), identity.end()));
  this->expect_matches_brute_force(reordered, 2.0);
}

// Enough particles that every stage runs on two threads; the list must not depend on how many.
// (No more threads than the default afterwards: libgomp's idle pool threads would slow the rest.)
TYPED_TEST(NeighbourBackendTest, SameListOnOneAndTwoThreads) {
  const Cloud c = random_cloud(20001, 1.0, 0.004, 4);
  const int threads = omp_get_max_threads();
  NeighbourList serial, parallel;
  omp_set_num_threads(1);
  this->backend.build(c.input(2.0), serial);
  omp_set_num_threads(2);
  this->backend.build(c.input(2.0), parallel);
  omp_set_num_threads(threads);
  EXPECT_TRUE(parallel == serial);
  this->expect_matches_brute_force(c, 2.0);
}

// Once a backend has built a list for some particles, building it again allocates nothing.
TYPED_TEST(NeighbourBackendTest, RebuildAllocatesNothing) {
  const Cloud c = half_refined(40, 0.01, 0.013);
  NeighbourList list;
  this->backend.build(c.input(2.0), list);
  const std::size_t before = test_support::heap_allocations();
  this->backend.build(c.input(2.0), list);
  EXPECT_EQ(test_support::heap_allocations(), before);
}

// The four-at-a-time inner loop keeps bitwise the pairs of the scalar within_support, including
// pairs a rounding error from the cutoff.
// Periodic axes: every backend, wrapped, finds the minimum-image pairs of a direct O(N^2) search,
// and all wrapped backends agree bitwise.
std::vector<std::vector<std::uint32_t>> minimum_image_pairs(const Cloud& c, double support, double lx, double ly) {
  std::vector<std::vector<std::uint32_t>> lists(c.x.size());
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::size_t j = 0; j < c.x.size(); ++j) {
      double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j];
      if (lx > 0) dx -= lx * std::nearbyint(dx / lx);
      if (ly > 0) dy -= ly * std::nearbyint(dy / ly);
      if (i != j && within_support(dx, dy, c.h[i], c.h[j], support)) lists[i].push_back(static_cast<std::uint32_t>(j));
    }
  return lists;
}

TYPED_TEST(NeighbourBackendTest, PeriodicAxesFindMinimumImagePairs) {
  for (const auto& [lx, ly] : {std::pair{1.0, 0.0}, std::pair{0.0, 1.0}, std::pair{1.0, 1.0}}) {
    Cloud c = random_cloud(1500, 1.0, 0.02, 13);
    for (std::size_t k = 0; k < 40; ++k) {  // crowd the corners and edges
      c.add(0.001 * static_cast<double>(k), 0.999 - 0.001 * static_cast<double>(k), 0.02);
      c.add(0.9995, 0.02 * static_cast<double>(k) / 40.0, 0.01);
    }
    PeriodicSearch wrapped(std::make_unique<TypeParam>(), PeriodicBox{0.0, lx, 0.0, ly});
    PeriodicSearch reference(std::make_unique<BruteForceSearch>(), PeriodicBox{0.0, lx, 0.0, ly});
    NeighbourList got, expected;
    wrapped.build(c.input(2.0), got);
    reference.build(c.input(2.0), expected);
    EXPECT_TRUE(got == expected);
    const auto direct = minimum_image_pairs(c, 2.0, lx, ly);
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      const auto list = got.of(i);
      ASSERT_EQ(std::vector<std::uint32_t>(list.begin(), list.end()), direct[i]) << "particle " << i << ", lx " << lx;
    }
    EXPECT_EQ(wrapped.search_order().size(), c.x.size());  // the particles only, no images
  }
}

TEST(PeriodicSearch, RefusesAPeriodShorterThanTwoCutoffs) {
  Cloud c = lattice(4, 4, 0.1, 0.13);
  PeriodicSearch search(std::make_unique<LinkedCellSearch>(), PeriodicBox{0.0, 0.4, 0.0, 0.0});
  NeighbourList list;
  EXPECT_THROW(search.build(c.input(2.0), list), std::invalid_argument);
}

TEST(FindNeighboursInRun, MatchesWithinSupport) {
  Cloud c = random_cloud(600, 1.0, 0.0, 12);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.02, 0.1);
  for (double& h : c.h) h = u(rng);
  for (int k = 0; k < 100; ++k) c.add(c.x[k] + 2.0 * 0.5 * (c.h[k] + c.h[k + 1]), c.y[k], c.h[k + 1]);
  std::vector<std::uint32_t> identity(c.x.size());
  std::iota(identity.begin(), identity.end(), 0u);
  GatheredParticles p;
  p.gather(c.input(2.0), identity);
  std::vector<std::uint32_t> found(c.x.size()), expected;
  for (std::size_t self = 0; self < c.x.size(); ++self) {
    for (const std::size_t begin : {std::size_t{0}, std::size_t{3}}) {
      expected.clear();
      for (std::size_t j = begin; j < c.x.size(); ++j)
        if (j != self && within_support(c.x[self] - c.x[j], c.y[self] - c.y[j], c.h[self], c.h[j], 2.0))
          expected.push_back(static_cast<std::uint32_t>(j));
      const std::size_t count = find_neighbours_in_run(p, self, begin, c.x.size(), 2.0, found.data());
      ASSERT_EQ(std::vector<std::uint32_t>(found.begin(), found.begin() + count), expected) << "particle " << self;
    }
  }
}

// The counting sort behind the cell grid and the quadtree: stable, on one thread or two, and with
// more buckets than items (a tank's grid), where it sorts in place on one.
TEST(BucketSort, StableOnOneAndTwoThreads) {
  const int threads = omp_get_max_threads();
  for (const std::size_t buckets : {700u, 120000u}) {
    std::mt19937 rng(6);
    std::vector<std::uint32_t> bucket_of(50000);
    for (auto& b : bucket_of) b = static_cast<std::uint32_t>(rng() % buckets);
    std::vector<std::uint32_t> expected(bucket_of.size());
    std::iota(expected.begin(), expected.end(), 0u);
    std::stable_sort(expected.begin(), expected.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return bucket_of[a] < bucket_of[b]; });
    for (const int t : {1, 2}) {
      omp_set_num_threads(t);
      BucketSort sort;
      sort.sort(bucket_of, buckets);
      ASSERT_TRUE(std::equal(sort.order().begin(), sort.order().end(), expected.begin(), expected.end()));
      ASSERT_EQ(sort.bucket_start().size(), buckets + 1);
      for (std::size_t b = 0; b < buckets; ++b)
        for (std::uint32_t k = sort.bucket_start()[b]; k < sort.bucket_start()[b + 1]; ++k)
          ASSERT_EQ(bucket_of[sort.order()[k]], b);
      ASSERT_EQ(sort.bucket_start()[buckets], bucket_of.size());
    }
  }
  omp_set_num_threads(threads);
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
  // The cutoff, enlarged by a few rounding errors of the binning (see CellGrid::build).
  EXPECT_GE(search.grid().cell_size(), 0.026);
  EXPECT_NEAR(search.grid().cell_size(), 0.026, 1e-12);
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

// A block of water and, after it in the store, as many particles with no neighbour (a dam break's
// walls above the water, in cell order): equal particle counts would give one thread 95 % of the
// pairs. The shares cover the particles in order, and each holds its part of the work (a pair
// or a particle one unit) to within one block of the densest particles.
TEST(NeighbourList, SharesHoldEqualWorkAndCoverEveryParticleOnce) {
  Cloud c = lattice(40, 40, 1.0, 1.3);
  for (int k = 0; k < 1600; ++k) c.add(100.0 + 10.0 * k, 0.0, 1.3);
  LinkedCellSearch search;
  NeighbourList list;
  search.build(c.input(2.0), list);
  std::size_t work = 0, densest = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    work += list.count[i] + 1;
    densest = std::max<std::size_t>(densest, list.count[i] + 1);
  }
  ASSERT_EQ(work, list.pair_count() + list.size());
  for (const std::size_t parts : {1u, 2u, 3u, 7u}) {
    std::size_t next = 0;
    for (std::size_t part = 0; part < parts; ++part) {
      const auto [begin, end] = list.share(part, parts);
      EXPECT_EQ(begin, next) << parts << " parts, part " << part;
      std::size_t share_work = 0;
      for (std::size_t i = begin; i < end; ++i) share_work += list.count[i] + 1;
      EXPECT_NEAR(static_cast<double>(share_work), static_cast<double>(work) / static_cast<double>(parts),
                  static_cast<double>(NeighbourList::block * densest))
          << parts << " parts, part " << part;
      next = end;
    }
    EXPECT_EQ(next, list.size()) << parts << " parts";
  }
}

}  // namespace
}  // namespace sph
