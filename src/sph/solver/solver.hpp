#pragma once
// The WCSPH solver. It is assembled once from SolverOptions into
//   neighbour search -> [summation density] -> Tait pressure -> [continuity / strain rate]
//   -> momentum (+ the enabled viscous terms)
// around an integrator (predict -> evaluate -> correct). What a scene does not enable is not in
// the pipeline; pass_names() says what is.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/geometry/shapes.hpp"
#include "sph/kernels/kernels.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/particles/cell_grid.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/physics/equation_of_state.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/pass.hpp"
#include "sph/time/integrator.hpp"
#include "sph/time/time_step.hpp"

namespace sph {

enum class DensityForm { continuity, summation };
// "continuity" or "summation"; throws std::invalid_argument otherwise.
DensityForm parse_density_form(std::string_view name);
std::string_view to_string(DensityForm form);

// The box the particles live in. A periodic axis wraps (its limits must be finite); on the other
// axes a fluid particle outside the box has escaped, through a wall or out of an open tank.
struct Domain {
  double x_min = -std::numeric_limits<double>::infinity(), x_max = std::numeric_limits<double>::infinity();
  double y_min = -std::numeric_limits<double>::infinity(), y_max = std::numeric_limits<double>::infinity();
  bool periodic_x = false, periodic_y = false;
  bool contains(double x, double y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }
};

// What happens to a fluid particle that escapes the domain.
enum class EscapePolicy {
  stop,    // the run stops with a diagnosis (the default: losing fluid is usually a bug)
  remove,  // the particle is removed and counted
};

// A wall that moves with a prescribed velocity: the particles with ids in [first_id, end_id).
struct WallMotion {
  std::uint64_t first_id, end_id;
  std::function<std::array<double, 2>(double t)> velocity;
};

struct SolverOptions {
  Kernel kernel = CubicSpline{};
  NeighbourBackend neighbour_backend = NeighbourBackend::linked_cells;
  DensityForm density = DensityForm::continuity;
  IntegratorKind integrator = IntegratorKind::verlet;
  TaitEquationOfState eos;
  double mu = 0.0;                    // dynamic viscosity; > 0 adds the Newtonian stress of (16)
  double artificial_viscosity = 0.0;  // Monaghan's alpha; > 0 adds it
  double gravity_x = 0.0, gravity_y = -9.81;
  TimeStepOptions time_step;
  int sort_interval = 20;  // steps between re-sorts of the store into cell order (0: never)
  Domain domain;
  EscapePolicy escaped = EscapePolicy::stop;
  std::vector<Rectangle> outlets;  // fluid particles entering one are removed (a drain)
  std::vector<WallMotion> wall_motions;
};

// Thrown when the state becomes unphysical; what() is the diagnosis.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StepReport {
  double dt;
  TimeStepLimit limit;
};

// The passes of one step in order; the forces (pressure on) start at first_force. A scheme that
// drifts the density after the kick gets the continuity rate of the new velocity from the last.
struct Pipeline {
  std::vector<std::unique_ptr<Pass>> passes;
  std::size_t first_force = 0;
  std::unique_ptr<Pass> density_rate_after_kick;
};

class Solver {
 public:
  Solver(ParticleStore& store, SolverOptions options);
  ~Solver();

  // Evaluates the rates and pressure at the initial state (so that diagnostics and leapfrog's
  // first half kick have them). Called by the constructor.
  void evaluate();

  // One time step, at most max_dt long (to land on output times). Throws SimulationError when a
  // value goes non-finite or a fluid particle leaves the domain; the store then holds the state
  // that failed the check.
  StepReport step(double max_dt = std::numeric_limits<double>::infinity());

  double time() const { return time_; }
  std::size_t steps() const { return steps_; }
  // Fluid particles removed so far: through an outlet, or escaped under EscapePolicy::remove.
  std::size_t removed_at_outlets() const { return removed_at_outlets_; }
  std::size_t removed_escaped() const { return removed_escaped_; }
  double removed_mass() const { return removed_mass_; }
  const SolverOptions& options() const { return options_; }
  const NeighbourList& neighbours() const { return neighbours_; }
  std::vector<std::string> pass_names() const;
  std::string_view integrator_name() const { return integrator_->name(); }
  std::string_view neighbour_search_name() const { return search_->name(); }

 private:
  void build_neighbours();
  void check_state() const;
  // Moves the walls with a prescribed motion from t0 to t1 (midpoint rule) and sets their
  // velocity to the one at t1.
  void move_walls(double t0, double t1);
  void wrap_periodic();
  // Removes fluid particles in an outlet or (EscapePolicy::remove) outside the domain; returns
  // whether any went.
  bool remove_leaving_fluid();

  ParticleStore& store_;
  SolverOptions options_;
  double support_;
  std::unique_ptr<NeighbourSearch> search_;
  std::unique_ptr<Integrator> integrator_;
  PairTable pair_table_;  // before pipeline_: its passes refer to it
  Pipeline pipeline_;
  NeighbourList neighbours_;
  CellGrid sort_grid_;
  std::vector<std::uint8_t> remove_flag_;
  double time_ = 0.0;
  std::size_t steps_ = 0;
  std::size_t removed_at_outlets_ = 0, removed_escaped_ = 0;
  double removed_mass_ = 0.0;
};

}  // namespace sph
