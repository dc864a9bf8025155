#include "sph/time/time_bins.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

#include "sph/particles/parallel.hpp"

namespace sph {

double particle_time_step(const ParticleStore& s, std::size_t i, const TimeStepOptions& o, const TaitEquationOfState& eos,
                          TimeStepLimit* limit) {
  TimeStepLimit set_by = TimeStepLimit::fixed;
  double dt = o.fixed_dt;
  if (o.adaptive) {
    const double speed = std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
    dt = o.cfl * s.h[i] / (eos.sound_speed(s.rho[i]) + speed);
    set_by = TimeStepLimit::acoustic;
    if (s.enabled(OptionalField::acceleration) && s.kind[i] == ParticleKind::fluid) {
      const double a = std::sqrt(s.ax[i] * s.ax[i] + s.ay[i] * s.ay[i]);
      const double force = a > 0.0 ? o.cfl * std::sqrt(s.h[i] / a) : dt;
      if (force < dt) dt = force, set_by = TimeStepLimit::force;
    }
    const double nu = o.mu / eos.rho0 + o.artificial_viscosity * eos.c0 * s.h[i] / 8.0;
    if (nu > 0.0) {
      const double viscous = 0.125 * s.h[i] * s.h[i] / nu;
      if (viscous < dt) dt = viscous, set_by = TimeStepLimit::viscous;
    }
  }
  if (limit) *limit = set_by;
  return dt;
}

void particle_time_steps(const ParticleStore& s, const TimeStepOptions& o, const TaitEquationOfState& eos,
                         ParticleSteps& steps) {
  steps.dt.resize(s.size());
  steps.limit.resize(s.size());
  parallel_for_particles(s.size(), [&](std::size_t i) { steps.dt[i] = particle_time_step(s, i, o, eos, &steps.limit[i]); });
}

namespace {

// The smallest k with dt / 2^k <= own (at most max_bin).
std::uint8_t bin_of(double dt, double own, int max_bin) {
  int k = 0;
  while (k < max_bin && dt / static_cast<double>(1u << k) > own) ++k;
  return static_cast<std::uint8_t>(k);
}

// No fluid particle more than one bin coarser than a neighbour, and no boundary particle coarser
// than its finest fluid neighbour: a dynamic wall holds the fluid off by the density its
// neighbours' approach gives it, and a wall a step behind them lets them in. Sweeps raise a bin to
// its finest neighbour's (less one for fluid), until none changes: a bin travels one neighbour a
// sweep and falls by one at each fluid particle, and a wall's list holds only fluid, so 2 depth + 1
// sweeps at most. Each sweep reads the last one's bins (the halo's, their owners'): the same on
// any thread count and over processes.
void limit_by_neighbours(ParticleStore& s, const NeighbourList& list, int depth, const OwnParticles& own) {
  const std::size_t mine = own.of(s.size());
  std::vector<std::uint8_t> raised(s.bin);
  for (int sweep = 0; sweep <= 2 * depth; ++sweep) {
    bool changed = false;
#pragma omp parallel for reduction(|| : changed) schedule(static) if (s.size() >= min_particles_for_threads)
    for (std::size_t i = 0; i < s.size(); ++i) {
      const int lag = s.kind[i] == ParticleKind::fluid ? 1 : 0;
      std::uint8_t k = s.bin[i];
      for (const std::uint32_t j : list.of(i))
        if (s.bin[j] > k + lag) k = static_cast<std::uint8_t>(s.bin[j] - lag);
      raised[i] = k;
      changed = changed || (i < mine && k != s.bin[i]);
    }
    s.bin.swap(raised);  // every entry of raised is written by the next sweep
    own.share_with_halo(s.bin);
    if (own.largest(changed ? 1.0 : 0.0) == 0.0) break;
  }
}

}  // namespace

BinChoice assign_time_bins(ParticleStore& s, const ParticleSteps& steps, const NeighbourList& neighbours,
                           const TimeBinOptions& options, double max_dt, const OwnParticles& own) {
  const std::size_t n = s.size(), mine = own.of(n);
  const int most = std::max(1, options.bins);
  // The finest step over the processes, and what set it (the first process's that has it).
  std::vector<std::uint64_t> finest;  // each process's: the step's bits, its limit
  if (const auto at = std::min_element(steps.dt.begin(), steps.dt.begin() + static_cast<std::ptrdiff_t>(mine));
      at != steps.dt.begin() + static_cast<std::ptrdiff_t>(mine))
    finest = {std::bit_cast<std::uint64_t>(*at), static_cast<std::uint64_t>(steps.limit[static_cast<std::size_t>(at - steps.dt.begin())])};
  finest = own.every(finest);
  if (finest.empty()) return {std::min(max_dt, std::numeric_limits<double>::max()), 0, TimeStepLimit::output};
  std::size_t first = 0;
  for (std::size_t p = 2; p < finest.size(); p += 2)
    if (std::bit_cast<double>(finest[p]) < std::bit_cast<double>(finest[first])) first = p;
  const double dt_min = std::bit_cast<double>(finest[first]);
  // A coarse step dt puts particle i in bin k_i = ceil(log2(dt / dt_i)), and a unit of time costs
  // (sum_i 2^k_i pairs_i + sub_step_cost n 2^depth) / dt. The cost falls as 1 / dt between the
  // steps where a particle drops a bin, so the candidates are dt_min 2^(c / 16), c / 16 < bins - 1,
  // costed from a histogram of log2(dt_i / dt_min) in sixteenths weighted by the particles' pairs:
  // the best within 2^(1/16). (The steps of particles whose h a split halved are a factor 2 apart
  // give or take their sound speeds, so dt_min 2^m alone would often put the coarse particles one
  // bin too fine.)
  constexpr int per_octave = 16;
  const int candidates = (most - 1) * per_octave + 1;
  std::vector<double> histogram(2 * static_cast<std::size_t>(candidates), 0.0);  // pairs, then particles
  double* const pairs_by = histogram.data();
  double* const particles_by = histogram.data() + candidates;
  const bool listed = neighbours.size() == n;
#pragma omp parallel for reduction(+ : pairs_by[:candidates], particles_by[:candidates]) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < mine; ++i) {
    const double sixteenths = std::floor(per_octave * std::log2(steps.dt[i] / dt_min));
    const auto b = static_cast<std::size_t>(std::clamp(sixteenths, 0.0, static_cast<double>(candidates - 1)));
    pairs_by[b] += listed ? neighbours.count[i] : 0.0;
    particles_by[b] += 1.0;
  }
  own.total(histogram);
  const double particles = std::accumulate(particles_by, particles_by + candidates, 0.0);
  double best_dt = dt_min, best_cost = std::numeric_limits<double>::infinity();
  for (int c = 0; c < candidates; ++c) {
    double evaluations = 0.0;
    int depth = 0;
    for (int b = 0; b < candidates; ++b) {
      if (particles_by[b] == 0.0) continue;
      const int k = c > b ? (c - b + per_octave - 1) / per_octave : 0;
      evaluations += std::ldexp(pairs_by[b], k);
      depth = std::max(depth, k);
    }
    const double dt = dt_min * std::exp2(static_cast<double>(c) / per_octave);
    const double cost = (evaluations + sub_step_cost * particles * std::ldexp(1.0, depth)) / dt;
    if (cost < best_cost * (1.0 - 1e-12)) best_dt = dt, best_cost = cost;  // a tie goes to the shorter step
  }
  BinChoice choice{best_dt, 0, static_cast<TimeStepLimit>(finest[first + 1])};
  if (max_dt < choice.dt) choice.dt = max_dt, choice.limit = TimeStepLimit::output;
  s.bin.resize(n);
  parallel_for_particles(n, [&](std::size_t i) { s.bin[i] = bin_of(choice.dt, steps.dt[i], most - 1); });
  const std::uint8_t deepest = mine ? *std::max_element(s.bin.begin(), s.bin.begin() + static_cast<std::ptrdiff_t>(mine)) : 0;
  choice.depth = static_cast<int>(own.largest(deepest));
  if (choice.depth > 0) limit_by_neighbours(s, neighbours, choice.depth, own);
  return choice;
}

std::vector<std::size_t> bin_counts(const ParticleStore& s) {
  std::vector<std::size_t> counts;
  for (const std::uint8_t k : s.bin) {
    if (k >= counts.size()) counts.resize(k + 1u, 0);
    ++counts[k];
  }
  return counts;
}

}  // namespace sph
