#pragma once
// Local time stepping: particles advance in power-of-two time bins (the hierarchical steps of
// Gadget, Springel 2005, and SWIFT). A coarse step of dt is 2^depth sub-steps; a particle in bin k
// steps dt / 2^k, from its own limits (the acoustic, force and viscous limits of time_step.hpp,
// each with the particle's own h, c, v and a), and no fluid particle is more than one bin coarser
// than any neighbour (Saitoh & Makino 2009's limiter, at its tightest): a particle that is struck
// by a fast neighbour sees it coming within its own step. A wall or outlet particle is no coarser
// than its finest fluid neighbour. Bins are set at each coarse step, when every
// particle is at the end of its step.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/own_particles.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/physics/equation_of_state.hpp"
#include "sph/time/time_step.hpp"

namespace sph {

inline constexpr int most_time_bins = 8;  // steps down to dt / 128

struct TimeBinOptions {
  int bins = 4;  // at most this many (1 to most_time_bins): steps of dt, dt/2, ... dt/2^(bins-1)
};

// One particle's own step from the limits of time_step.hpp, and which limit set it.
double particle_time_step(const ParticleStore& store, std::size_t i, const TimeStepOptions& options,
                          const TaitEquationOfState& eos, TimeStepLimit* limit = nullptr);
// Each particle's own step, the first of the own particles (the first `own` of the store) with
// the smallest step (`own` when there are none), and which limit set that one's.
struct ParticleSteps {
  std::vector<double> dt;
  std::size_t finest = 0;
  TimeStepLimit finest_limit = TimeStepLimit::acoustic;
};
void particle_time_steps(const ParticleStore& store, const TimeStepOptions& options, const TaitEquationOfState& eos,
                         ParticleSteps& steps, std::size_t own = std::numeric_limits<std::size_t>::max());

struct BinChoice {
  double dt = 0.0;  // the coarse step
  int depth = 0;    // its sub-steps: 2^depth
  TimeStepLimit limit = TimeStepLimit::acoustic;  // what set the finest particle's step (or output)
};

// Each bin's step, dt / 2^k for k = 0 .. depth (zero beyond).
inline std::array<double, most_time_bins> bin_steps(const BinChoice& bins) {
  std::array<double, most_time_bins> steps{};
  for (int k = 0; k <= bins.depth; ++k) steps[static_cast<std::size_t>(k)] = std::ldexp(bins.dt, -k);
  return steps;
}

// The work of a coarse step in bins, in units of one pair of a pair pass: a particle's evaluation
// costs its pairs, and every sub-step costs every particle about sub_step_cost pairs besides (the
// drift, the prediction, the search's binning, the per-particle parts of the passes).
inline constexpr double sub_step_cost = 4.0;

// Chooses the coarse step that costs least, between dt_min and dt_min 2^(bins - 1) (dt_min the
// smallest particle's step) and no longer than max_dt, and writes each particle's bin into
// store.bin: the smallest k with dt / 2^k <= its own step, raised by the neighbour rule over
// `neighbours` (full lists). Over processes (`own`) the costs are of every process's own
// particles, and each sweep of the neighbour rule reads the halo's bins from their owners.
BinChoice assign_time_bins(ParticleStore& store, const ParticleSteps& steps, const NeighbourList& neighbours,
                           const TimeBinOptions& options, double max_dt = std::numeric_limits<double>::infinity(),
                           const OwnParticles& own = {});

// How many particles each bin holds (index: bin).
std::vector<std::size_t> bin_counts(const ParticleStore& store);

}  // namespace sph
