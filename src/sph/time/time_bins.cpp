#include "sph/time/time_bins.hpp"

#include <algorithm>
#include <array>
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
                         ParticleSteps& steps, std::size_t own) {
  const std::size_t n = s.size(), mine = std::min(own, n);
  steps.dt.resize(n);
  // The finest own particle found in the same pass: a NaN first (the step fails on it), then the
  // smaller step, then the lower index, so that every thread count finds the same one.
  const auto finer = [&](std::size_t a, std::size_t b) {
    const double da = steps.dt[a], db = steps.dt[b];
    if (std::isnan(da) != std::isnan(db)) return std::isnan(da);
    return da != db && !std::isnan(da) ? da < db : a < b;
  };
  std::size_t finest = mine;
#pragma omp parallel if (n >= min_particles_for_threads)
  {
    std::size_t local = mine;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      steps.dt[i] = particle_time_step(s, i, o, eos);
      if (i < mine && (local == mine || finer(i, local))) local = i;
    }
#pragma omp critical(sph_finest_particle_step)
    if (local != mine && (finest == mine || finer(local, finest))) finest = local;
  }
  steps.finest = finest;
  if (finest < mine) particle_time_step(s, finest, o, eos, &steps.finest_limit);
}

namespace {

// The histogram of the bin choice: sixteenths of an octave of a particle's step over the finest.
constexpr int per_octave = 16;

// floor(per_octave log2 r) for r >= 1, and `last` from 2^(last / per_octave) on (NaN too): the
// octave is r's binary exponent and the sixteenth within it is counted against 2^(j / 16) (a
// log2 a particle cost more than the rest of the choice).
class Sixteenths {
 public:
  explicit Sixteenths(int last) : last_(last), top_(std::exp2(last / per_octave)) {
    for (int j = 0; j < per_octave; ++j) bound_[static_cast<std::size_t>(j)] = std::exp2(static_cast<double>(j) / per_octave);
  }
  std::size_t of(double r) const {
    if (!(r < top_)) return static_cast<std::size_t>(last_);
    const auto bits = std::bit_cast<std::uint64_t>(r);
    const int octave = static_cast<int>(bits >> 52) - 1023;  // r >= 1: positive, normal
    const double mantissa = std::bit_cast<double>((bits & 0x000f'ffff'ffff'ffffu) | 0x3ff0'0000'0000'0000u);  // in [1, 2)
    int sixteenth = 0;
    for (std::size_t j = 1; j < bound_.size(); ++j) sixteenth += mantissa >= bound_[j];
    return static_cast<std::size_t>(per_octave * octave + sixteenth);
  }

 private:
  int last_;
  double top_;
  std::array<double, per_octave> bound_{};
};

// The smallest k with dt / 2^k <= own (at most max_bin).
std::uint8_t bin_of(double dt, double own, int max_bin) {
  int k = 0;
  for (double step = dt; k < max_bin && step > own; step *= 0.5) ++k;  // halving is exact: dt / 2^k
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
  if (steps.finest < mine)
    finest = {std::bit_cast<std::uint64_t>(steps.dt[steps.finest]), static_cast<std::uint64_t>(steps.finest_limit)};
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
  const int candidates = (most - 1) * per_octave + 1;
  std::vector<double> histogram(2 * static_cast<std::size_t>(candidates), 0.0);  // pairs, then particles
  double* const pairs_by = histogram.data();
  double* const particles_by = histogram.data() + candidates;
  const bool listed = neighbours.size() == n;
  const Sixteenths sixteenths(candidates - 1);
#pragma omp parallel for reduction(+ : pairs_by[:candidates], particles_by[:candidates]) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < mine; ++i) {
    const std::size_t b = sixteenths.of(steps.dt[i] / dt_min);
    pairs_by[b] += listed ? neighbours.count[i] : 0.0;
    particles_by[b] += 1.0;
  }
  own.total(histogram);
  const double particles = std::accumulate(particles_by, particles_by + candidates, 0.0);
  std::vector<int> held;  // the sixteenths that hold particles (a few), in order
  for (int b = 0; b < candidates; ++b)
    if (particles_by[b] != 0.0) held.push_back(b);
  std::array<double, most_time_bins> evaluations_of{};  // 2^k: a bin's evaluations a coarse step
  for (std::size_t k = 0; k < evaluations_of.size(); ++k) evaluations_of[k] = std::ldexp(1.0, static_cast<int>(k));
  double best_dt = dt_min, best_cost = std::numeric_limits<double>::infinity();
  for (int c = 0; c < candidates; ++c) {
    double evaluations = 0.0;
    int depth = 0;
    for (const int b : held) {
      const int k = c > b ? (c - b + per_octave - 1) / per_octave : 0;
      evaluations += pairs_by[b] * evaluations_of[static_cast<std::size_t>(k)];
      depth = std::max(depth, k);
    }
    const double dt = dt_min * std::exp2(static_cast<double>(c) / per_octave);
    const double cost = (evaluations + sub_step_cost * particles * evaluations_of[static_cast<std::size_t>(depth)]) / dt;
    if (cost < best_cost * (1.0 - 1e-12)) best_dt = dt, best_cost = cost;  // a tie goes to the shorter step
  }
  BinChoice choice{best_dt, 0, static_cast<TimeStepLimit>(finest[first + 1])};
  if (max_dt < choice.dt) choice.dt = max_dt, choice.limit = TimeStepLimit::output;
  // The finest particle (on whichever process) takes the deepest bin, so every process knows the
  // depth; at depth 0 (often, without refinement) every bin is 0.
  choice.depth = bin_of(choice.dt, dt_min, most - 1);
  s.bin.resize(n);
  if (choice.depth == 0) {
    std::fill(s.bin.begin(), s.bin.end(), std::uint8_t{0});
    return choice;
  }
  parallel_for_particles(n, [&](std::size_t i) { s.bin[i] = bin_of(choice.dt, steps.dt[i], most - 1); });
  limit_by_neighbours(s, neighbours, choice.depth, own);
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
