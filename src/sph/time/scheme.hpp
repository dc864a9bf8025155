#pragma once
// A time-integration scheme is an ordered list of stages, and one step runs them in order (the
// model: PySPH's integrator steps, SPlisHSPlasH's TimeStep::step). The integrator's own stages
// (drift, kick, the density drift) update the store here; the stages that need the rest of the
// solver (the neighbour search, a group of passes, the boundaries, a change of the particle set)
// go through StepServices, which the solver implements and the integrator tests replace.
//
// Fluid particles move; boundary particles (walls, outflow layers) keep their position and
// velocity, but their density follows the continuity rate (dynamic boundary particles, Crespo
// 2008). A wall's never falls below rho0: below it the wall would have negative pressure and suck
// fluid in (DualSPHysics clamps it the same way); an outflow layer's may, since its suction is
// what draws the fluid out. The solver moves walls with a prescribed motion and the outflow
// layers over the same sub-interval as each drift.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sph/particles/particle_store.hpp"
#include "sph/time/step_profile.hpp"
#include "sph/time/time_bins.hpp"

namespace sph {

namespace io {
class Archive;
}

// The groups of passes a stage can evaluate (the solver assembles each from the scene).
enum class PassGroup : std::uint8_t {
  pilot_density,     // AKDE (27): summation density with the reference smoothing length
  smoothing_length,  // new h from the state: (24), (25), or AKDE's lambda_i h0
  density_filter,    // Shepard reinitialisation of the density
  density,           // [summation density (18)] and the rates: continuity (17), strain rate, diffusion
  forces,            // Tait pressure (3), momentum (16) with its enabled terms, the shifting vector
  density_rate,      // the density rate again, of the kicked velocity, on the same pairs
};
std::string_view to_string(PassGroup group);

enum class StageKind : std::uint8_t {
  drift,             // x += f dt v (fluid)
  kick,              // v += f dt a (fluid)
  drift_density,     // rho += f dt Drho; h by (26) when it is integrated
  leapfrog_kick,     // leapfrog (19): v, rho, h at half steps += dt_bar times their rates
  leapfrog_drift,    // x += dt v^{n+1/2}
  leapfrog_predict,  // v, rho, h at the full step, for the next step's rates
  shift,             // particle shifting moves the fluid (the solver computes the displacement)
  pilot_search,      // neighbours with the reference smoothing length (AKDE's pilot)
  search,            // neighbours, and the positions and h their pairs are computed at
  evaluate,          // a group of passes
  change_particles,  // splitting and merging; outlets take in fluid and drop what leaves them; a new search if the set changed
};

struct Stage {
  StageKind kind;
  double fraction = 1.0;                 // of dt: drift, kick, drift_density
  PassGroup group = PassGroup::density;  // evaluate
  int interval = 1;                      // evaluate: only on every interval-th step
};
// "drift 1/2", "evaluate forces", "evaluate density_filter every 30 steps".
std::string stage_name(const Stage& stage);

// What a step needs from the rest of the solver.
class StepServices {
 public:
  virtual ~StepServices() = default;
  virtual void search(bool pilot) = 0;
  // The full lists alone, for what reads them after the step (time bins' neighbour rule,
  // splitting's criteria, the diagnostics) but evaluates nothing on them.
  virtual void list_neighbours() { search(false); }
  // Local time stepping: the lists of the listed particles alone (nonzero entries), which the
  // next evaluations and shift then run over.
  virtual void search_listed(std::span<const std::uint8_t> listed) = 0;
  virtual void evaluate(PassGroup group) = 0;
  // Moves the walls with a prescribed motion from t0 to t1 and wraps periodic axes.
  virtual void move_boundaries(double t0, double t1) = 0;
  // Particle shifting over a step of dt, from the current pairs; wraps periodic axes.
  virtual void shift(double dt) = 0;
  // The same for the listed particles of the last search, each over its own step.
  virtual void shift_each(std::span<const double> steps) = 0;
  virtual void change_particles() = 0;
  // Local time stepping: particle i's own step limit at its present state (time_bins.hpp).
  virtual double own_time_step(std::size_t i) const = 0;
  // A run over processes, between the sub-steps of time bins: the halo's copies take their
  // owners' state; true when the halo was chosen again and the store renumbered (the lists are then
  // those of the particles before). One process: nothing to do.
  virtual bool refresh_halo() { return false; }
};

// What the scene switched on that changes the list of stages.
struct SchemeOptions {
  bool continuity = true;           // the density is integrated (17); false: set by summation (18)
  double wall_density_floor = 0.0;  // rho0
  bool integrate_smoothing_length = false;  // (26), integrated with the density
  bool smoothing_length_from_state = false; // (24), (25) or AKDE (27): h set before the search
  bool pilot_density = false;               // AKDE: a pilot search and density before that
  int density_filter_interval = 0;          // Shepard reinitialisation every N steps (0: never)
  bool shifting = false;
  bool time_bins = false;  // local time stepping (step_in_bins)
};

enum class IntegratorKind { leapfrog, verlet };
// "leapfrog" or "verlet"; throws std::invalid_argument otherwise.
IntegratorKind parse_integrator(std::string_view name);
std::string_view to_string(IntegratorKind kind);

class Scheme {
 public:
  Scheme(IntegratorKind kind, const SchemeOptions& options);

  std::string_view name() const { return to_string(kind_); }
  // One step, and the evaluation of the initial state (the rates the first step and the
  // diagnostics need).
  std::span<const Stage> stages() const { return stages_; }
  std::span<const Stage> initial_evaluation() const { return initial_; }
  // Whether a stage of a step or of the initial evaluation evaluates the group.
  bool evaluates(PassGroup group) const;
  // Allocates the fields the scheme keeps between steps.
  void enable_fields(ParticleStore& store) const;

  // Runs the stages of step number `step` (0, 1, ...) from t over dt, adding each stage's time to
  // `profile` (a search's to none: the solver splits it into its parts).
  void step(ParticleStore& store, double t, double dt, std::size_t step, StepServices& services, StepProfile& profile) {
    run(stages_, store, t, dt, step, services, profile);
  }
  void step(ParticleStore& store, double t, double dt, std::size_t step, StepServices& services) {
    StepProfile ignored;
    run(stages_, store, t, dt, step, services, ignored);
  }
  // One coarse step of local time stepping: 2^bins.depth sub-steps, a particle in bin k kicked
  // every 2^(depth - k) of them (time/binned_leapfrog.cpp, time/binned_verlet.cpp). Needs every
  // particle's rates at t and the full lists, and leaves the lists full at t + bins.dt.
  void step_in_bins(ParticleStore& store, double t, const BinChoice& bins, std::size_t step, StepServices& services,
                    StepProfile& profile);
  void evaluate_initial_state(ParticleStore& store, StepServices& services) {
    StepProfile ignored;
    run(initial_, store, 0.0, 0.0, 0, services, ignored);
  }
  // The memory a step keeps for the next (a checkpoint's part).
  void persist(io::Archive& archive);

 private:
  void run(std::span<const Stage> stages, ParticleStore& store, double t, double dt, std::size_t step,
           StepServices& services, StepProfile& profile);
  // The stages that bring the neighbours up to date with the state: [AKDE's pilot], [new h], search.
  void append_search(std::vector<Stage>& stages) const;
  std::vector<Stage> leapfrog_stages() const;  // time/leapfrog.cpp
  void leapfrog_in_bins(ParticleStore& store, double t, const BinChoice& bins, std::size_t step, StepServices& services,
                        StepProfile& profile);  // time/binned_leapfrog.cpp
  void verlet_in_bins(ParticleStore& store, double t, const BinChoice& bins, std::size_t step, StepServices& services,
                      StepProfile& profile);  // time/binned_verlet.cpp
  // Time bins: the particles whose step ended move into a finer bin if their limit asks for it.
  void wake(ParticleStore& store, const BinChoice& bins, std::span<const std::uint8_t> ended, const StepServices& services);
  std::vector<Stage> verlet_stages() const;    // time/verlet.cpp

  IntegratorKind kind_;
  SchemeOptions options_;
  std::vector<Stage> stages_, initial_;
  // Leapfrog's memory: the previous step (dt_bar = (dt_{n-1} + dt_n) / 2), and whether the
  // half-step state has been started from the initial one.
  double previous_dt_ = 0.0;
  bool started_ = false;
  // Local time stepping's sub-step scratch: each particle's step, whether it ends one, and
  // (binned Verlet) whether it is at its step's midpoint.
  std::vector<double> particle_step_;
  std::vector<std::uint8_t> ending_, midpoint_;
  // Binned Verlet: the time a particle's step velocity is of, against the event's (its step's
  // start before its midpoint, its end after), and its velocity and density held while the
  // midpoint's passes read the others at other times.
  std::vector<double> anchor_;
  std::vector<std::array<double, 3>> held_;
};

}  // namespace sph
