// Lists filtered from candidates found with a skin must be, bit for bit, the lists of a fresh
// search, while the candidates hold; and they must stop holding once a particle has used up its
// half of the skin (by moving, or by its h growing).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <random>

#include "sph/neighbours/linked_cells.hpp"
#include "sph/neighbours/periodic_search.hpp"
#include "sph/neighbours/skinned_lists.hpp"

namespace sph {
namespace {

struct State {
  std::vector<double> x, y, h;
  std::vector<std::uint64_t> id;
  SearchInput input(double support) const { return {x, y, h, support}; }
};

// A jittered lattice on the unit square with h of two sizes, as after splitting.
State jittered(unsigned seed) {
  State s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), u(0.0, 1.0);
  const int n = 60;
  const double dp = 1.0 / n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.x.push_back((i + 0.5 + jitter(rng)) * dp);
      s.y.push_back((j + 0.5 + jitter(rng)) * dp);
      s.h.push_back((u(rng) < 0.25 ? 0.65 : 1.3) * dp);
      s.id.push_back(s.id.size());
    }
  return s;
}

// Each particle moved in a random direction by up to `move`, its h grown by up to `grow`, wrapped
// into the unit square on the periodic axes.
void perturb(State& s, double move, double grow, unsigned seed, Periodicity periodic) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double r = move * u(rng), angle = 2.0 * M_PI * u(rng);
    s.x[i] += r * std::cos(angle);
    s.y[i] += r * std::sin(angle);
    if (periodic.lx > 0.0) s.x[i] -= std::floor(s.x[i]);
    if (periodic.ly > 0.0) s.y[i] -= std::floor(s.y[i]);
    s.h[i] += grow * u(rng);
  }
}

void expect_fresh_lists(Periodicity periodic) {
  const double support = 2.0, skin = 0.2;
  State s = jittered(7);
  auto make = [&]() -> std::unique_ptr<NeighbourSearch> {
    auto inner = std::make_unique<LinkedCellSearch>();
    if (periodic.lx == 0.0 && periodic.ly == 0.0) return inner;
    return std::make_unique<PeriodicSearch>(std::move(inner), PeriodicBox{0.0, periodic.lx, 0.0, periodic.ly});
  };
  const auto search = make();
  SkinnedLists kept(skin, periodic);
  NeighbourList candidates, filtered, fresh;
  EXPECT_FALSE(kept.hold(s.input(support), s.id));  // nothing searched yet
  search->build(SearchInput{s.x, s.y, s.h, kept.candidate_support(support)}, candidates);
  kept.searched(s.input(support), s.id);
  const State at_search = s;
  // The least width of the skin is skin * support * h_min; each particle may use half of it.
  const double h_min = *std::min_element(s.h.begin(), s.h.end()), reach = 0.5 * skin * support * h_min;
  for (unsigned step = 0; step < 3; ++step) {  // moves that add up to within the reach
    perturb(s, 0.2 * reach, 0.1 * reach / (0.5 * support), 100 + step, periodic);
    ASSERT_TRUE(kept.hold(s.input(support), s.id)) << "step " << step;
    kept.filter(s.input(support), candidates, filtered);
    search->build(s.input(support), fresh);
    EXPECT_TRUE(filtered == fresh) << "step " << step;
    EXPECT_GT(fresh.pair_count(), 10 * s.x.size());
    EXPECT_LT(fresh.pair_count(), candidates.pair_count());
    // Some particles' lists alone (local time stepping's sub-steps), the others' empty.
    std::vector<std::uint8_t> listed(s.x.size(), 0);
    for (std::size_t i = step; i < listed.size(); i += 3) listed[i] = 1;
    const SearchInput some{s.x, s.y, s.h, support, listed};
    kept.filter(some, candidates, filtered);
    search->build(some, fresh);
    EXPECT_TRUE(filtered == fresh && filtered.listed == listed) << "step " << step << ", some listed";
  }
  State moved = s;  // one particle just past its half of the skin from where it was searched
  moved.x[1234] = at_search.x[1234] + 1.01 * reach;
  moved.y[1234] = at_search.y[1234];
  EXPECT_FALSE(kept.hold(moved.input(support), moved.id));
  moved.x[1234] = at_search.x[1234] + 0.99 * reach;
  moved.h[1234] = at_search.h[1234];
  EXPECT_TRUE(kept.hold(moved.input(support), moved.id));
  State grown = moved;  // and at 0.99 of it, its h grown by a little more than the rest
  grown.h[1234] = at_search.h[1234] + 0.02 * reach / (0.5 * support);
  EXPECT_FALSE(kept.hold(grown.input(support), grown.id));
  State renumbered = s;
  std::swap(renumbered.id[3], renumbered.id[4]);  // a re-sort, a split or a removal
  EXPECT_FALSE(kept.hold(renumbered.input(support), renumbered.id));
}

TEST(SkinnedLists, FilteredCandidatesAreAFreshSearchsListsWhileTheyHold) { expect_fresh_lists({}); }

TEST(SkinnedLists, OnPeriodicAxesTheyTakeTheImageThePeriodicSearchFinds) {
  expect_fresh_lists({1.0, 0.0});
  expect_fresh_lists({1.0, 1.0});
}

}  // namespace
}  // namespace sph
