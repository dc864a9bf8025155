#include "sph/solver/distribution.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace sph {

namespace {

// Bisects the particles `which` into `parts` regions inside `box`: along the box's longer side,
// at the weight that gives each side its share, as Zoltan's RCB does.
void bisect(const ParticleStore& s, std::vector<std::uint32_t> which, int parts, Rectangle box, std::vector<Rectangle>& regions,
            std::vector<std::vector<std::uint32_t>>& members) {
  if (parts == 1 || which.empty()) {
    for (int k = 0; k < parts; ++k) {
      regions.push_back(box);
      members.push_back(k == 0 ? which : std::vector<std::uint32_t>{});
    }
    return;
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, total = 0.0;
  for (const std::uint32_t i : which) {
    x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    total += particle_cost(s.kind[i]);
  }
  const bool along_x = x1 - x0 >= y1 - y0;
  const auto& c = along_x ? s.x : s.y;
  std::sort(which.begin(), which.end(), [&](std::uint32_t a, std::uint32_t b) { return c[a] < c[b]; });
  const int left = parts / 2;
  const double wanted = total * left / parts;
  double weight = 0.0;
  std::size_t split = 0;
  while (split < which.size() && weight + particle_cost(s.kind[which[split]]) <= wanted) weight += particle_cost(s.kind[which[split++]]);
  const double cut = split < which.size() ? c[which[split]] : (along_x ? x1 : y1);
  Rectangle low = box, high = box;
  (along_x ? low.x1 : low.y1) = cut;
  (along_x ? high.x0 : high.y0) = cut;
  bisect(s, {which.begin(), which.begin() + static_cast<std::ptrdiff_t>(split)}, left, low, regions, members);
  bisect(s, {which.begin() + static_cast<std::ptrdiff_t>(split), which.end()}, parts - left, high, regions, members);
}

// The solver of a process: its own particles, and sums over the processes, each first hearing
// whether a process failed mid-step; the distribution sorts the own particles (the solver's sort
// would mix them with the halo).
SolverOptions options_of_a_process(const SolverOptions& options, Distribution& distribution) {
  SolverOptions own = options;
  own.sort_interval = 0;
  Distribution* d = &distribution;
  own.own = {.count = distribution.own_particles(),
             .sum =
                 [d](std::span<double> values) {
                   d->agree_none_failed();
                   d->sum_each(values);
                 },
             .max =
                 [d](double value) {
                   d->agree_none_failed();
                   return d->largest(value);
                 },
             .concatenate =
                 [d](std::span<const std::uint64_t> values) {
                   d->agree_none_failed();
                   return d->concatenate(values);
                 },
             .share =
                 [d](std::vector<std::uint8_t>& values) {
                   d->agree_none_failed();
                   d->share_with_halo(values);
                 },
             .refresh = [d](ParticleStore& local, std::size_t& count) { return d->refresh_halo(local, count); }};
  return own;
}

}  // namespace

std::vector<ProcessShare> estimate_shares(const ParticleStore& store, int processes, double halo_width) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<std::uint32_t> all(store.size());
  std::iota(all.begin(), all.end(), 0u);
  std::vector<Rectangle> regions;
  std::vector<std::vector<std::uint32_t>> members;
  bisect(store, std::move(all), processes, {-inf, -inf, inf, inf}, regions, members);
  std::vector<ProcessShare> shares(regions.size());
  for (std::size_t p = 0; p < regions.size(); ++p) shares[p].own = members[p].size();
  for (std::size_t p = 0; p < regions.size(); ++p)
    for (std::size_t q = 0; q < regions.size(); ++q) {
      if (p == q) continue;
      const Rectangle& g = regions[q];
      for (const std::uint32_t i : members[p])
        if (store.x[i] + halo_width >= g.x0 && store.x[i] - halo_width < g.x1 && store.y[i] + halo_width >= g.y0 &&
            store.y[i] - halo_width < g.y1)
          ++shares[q].halo;
    }
  return shares;
}

std::unique_ptr<Solver> start_distributed_solver(Distribution& distribution, const ParticleStore& global, ParticleStore& local,
                                                 const SolverOptions& options) {
  // The solver's first evaluation reads less far than its step; a step that reads further than
  // this first halo (deep open boundaries) is built again over a deeper one.
  std::size_t first_depth = 12;
  for (;;) {
    distribution.distribute(global, local, options, first_depth);
    auto solver = std::make_unique<Solver>(local, options_of_a_process(options, distribution));
    if (solver->halo_depth() < first_depth) {
      distribution.set_halo_depth(local, solver->halo_depth(), solver->own_particles());
      return solver;
    }
    first_depth = solver->halo_depth() + 1;
  }
}

std::unique_ptr<Solver> resume_distributed_solver(Distribution& distribution, const ParticleStore& global, ParticleStore& local,
                                                  const SolverOptions& options, io::Archive& processes) {
  distribution.resume(processes, global, local, options);
  return std::make_unique<Solver>(local, options_of_a_process(options, distribution), distribution.resumed_solver_state());
}

}  // namespace sph
