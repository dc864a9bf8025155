#pragma once
// The WCSPH solver. It is assembled once from SolverOptions: a time-integration scheme (a list of
// stages, time/scheme.hpp) and the groups of passes its stages evaluate, each group holding only
// what the scene enabled:
//   search            neighbour list, and the state the pairs are computed at (pair_geometry.hpp)
//   pilot_density     [AKDE's pilot density]           smoothing_length  [(24), (25), AKDE]
//   density_filter    [Shepard filter]                 density           [summation (18)], rates
//   forces            Tait pressure (3), momentum (16) with its terms      density_rate  [rates]
// and, at the point where the particle set changes, [splitting and merging] and the outlets.
// stage_names() and pass_names() say what a scene runs.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/boundary/open_boundaries.hpp"
#include "sph/boundary/walls.hpp"
#include "sph/geometry/shapes.hpp"
#include "sph/kernels/kernels.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/neighbours/skinned_lists.hpp"
#include "sph/particles/cell_grid.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/physics/equation_of_state.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/particle_shifting.hpp"
#include "sph/physics/pass.hpp"
#include "sph/physics/smoothing_length.hpp"
#include "sph/refinement/refinement.hpp"
#include "sph/solver/boundary_lists.hpp"
#include "sph/time/scheme.hpp"
#include "sph/time/time_bins.hpp"
#include "sph/time/time_step.hpp"

namespace sph {

namespace io {
class Archive;
}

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
  // The highest wall particle as built (-inf without walls): fluid out of the box above it went
  // over the walls, not through one.
  double walls_top = -std::numeric_limits<double>::infinity();
  bool contains(double x, double y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }
  // Out of the box above the walls' top: sideways, or up through a box's top that lies above them
  // (a closed tank's top is its lid's wall).
  bool thrown_over_walls(double x, double y) const {
    return !contains(x, y) && y > walls_top && (x < x_min || x > x_max || (y > y_max && y_max > walls_top));
  }
};

// What happens to a fluid particle that escapes the domain.
enum class EscapePolicy {
  stop,             // the run stops with a diagnosis (the default: losing fluid is usually a bug)
  remove,           // the particle is removed and counted
  remove_splashes,  // removed and counted if thrown over the walls; through a wall, the run stops
};

// A drag on the fluid from the start until `until`, v <- v exp(-dt / time_scale) after every
// (coarse) step: a start lattice settles into the SPH forces' own equilibrium without the acoustic
// noise its rearrangement releases, which nothing else damps at rest (water at rest, docs/reports/
// validation.md#walls). Not a physical force: a run measures from `until` on.
struct StartDamping {
  double until = 0.0;       // [s]
  double time_scale = 0.0;  // [s]
};

// The stability methods a scene can switch on (physics/terms/ and physics/ say what each does).
struct ArtificialPressureOptions {  // (20)-(21), Monaghan 2000
  double eps = 0.2, eps_positive = 0.01;
  int n = 4;
};
struct RepulsionOptions {  // (22), Monaghan 1994
  double beta = 0.0;        // strength beta v_max^2 ...
  double v_max = 0.0;       // ... [m/s]
  double r0_over_dp = 1.0;  // cut-off in units of the pair's spacing
  int n1 = 12, n2 = 6;
  bool fluid_pairs = false;  // also between fluid particles (else fluid-boundary only)
};
enum class DensityDiffusionForm { molteni, fourtakas };
struct DensityDiffusionOptions {  // delta-SPH
  DensityDiffusionForm form = DensityDiffusionForm::molteni;
  double delta = 0.1;
};

// An outlet (a drain): fluid that enters its region leaves the fluid, and its mass is counted as
// drained. Without a velocity the particles are removed there. With one, the region is the
// paper's outflow layer: particles that carry the prescribed velocity and obey continuity (17)
// and the EOS (3). The paper's layer particles stand still, so the fluid must push its way into
// them, and drain well below rho V b so (docs/reports/tank_drain.md). Ours move: fluid that enters the layer
// joins it, and the layer's particles are removed at its far side. The velocity is the mean over
// the outlet's section, and the fluid enters a slot as a contracted jet that fills only part of
// the layer (the vena contracta), so the layer moves at V / (its filled share): it carries
// rho V times the section whatever the contraction, as a pump would.
struct OutletOptions {
  Rectangle region;
  std::optional<std::array<double, 2>> velocity;  // after the ramp [m/s]
  double ramp = 0.0;                              // the velocity grows linearly from 0 over `ramp` s
  std::array<double, 2> velocity_at(double t) const;
};

// An outflow layer's particles move at most 1 / min_outflow_layer_fill times the prescribed
// velocity: a layer filled less means the fluid cannot follow (it is starved), and a faster
// layer would not help it.
inline constexpr double min_outflow_layer_fill = 0.25;

// The viscous force: the paper's Newtonian stress (16), from the strain rate of a first pass, or
// Morris, Fox & Zhu's (1997) laminar term, in the momentum pass alone
// (physics/terms/laminar_viscosity_morris1997.hpp).
enum class ViscousForm { stress, morris };
// "stress" or "morris"; throws std::invalid_argument otherwise.
ViscousForm parse_viscous_form(std::string_view name);
std::string_view to_string(ViscousForm form);

// The skin of the default dam break's fastest runs (0.1 - 0.3 ran alike:
// docs/reports/performance.md#neighbour-lists-kept-with-a-skin).
inline constexpr double default_neighbour_skin = 0.2;

struct SolverOptions {
  Kernel kernel = CubicSpline{};
  NeighbourBackend neighbour_backend = NeighbourBackend::linked_cells;
  DensityForm density = DensityForm::continuity;
  IntegratorKind integrator = IntegratorKind::verlet;
  TaitEquationOfState eos;
  double mu = 0.0;                    // dynamic viscosity; > 0 adds the viscous force
  ViscousForm viscous_form = ViscousForm::stress;
  double artificial_viscosity = 0.0;  // Monaghan's alpha; > 0 adds it
  std::optional<ArtificialPressureOptions> artificial_pressure;
  std::optional<RepulsionOptions> repulsion;
  SmoothingLengthOptions smoothing_length;
  std::optional<DensityDiffusionOptions> density_diffusion;
  std::optional<ShiftingOptions> shifting;
  int shepard_interval = 0;  // Shepard filter of the density every N steps (0: never)
  std::optional<StartDamping> start_damping;
  std::optional<RefinementOptions> refinement;  // particle splitting (and merging)
  double gravity_x = 0.0, gravity_y = -9.81;
  TimeStepOptions time_step;
  std::optional<TimeBinOptions> time_bins;  // local time stepping (continuity, h fixed or by (26))
  int sort_interval = 20;  // steps between re-sorts of the store into cell order (0: never)
  // The candidates' cutoff beyond the pairs' (skinned_lists.hpp), a fraction of it; 0: a search
  // every step.
  double neighbour_skin = default_neighbour_skin;
  PairData pair_data = PairData::store;  // the pairs' kernel values: once by the search, or by every pass
  Domain domain;
  EscapePolicy escaped = EscapePolicy::stop;
  // A run over processes (distribution.hpp): the process's own particles; by default every one.
  OwnParticles own;
  std::vector<OutletOptions> outlets;
  std::vector<OpeningOptions> openings;  // open boundaries' buffer zones
  std::vector<WallMotion> wall_motions;
  WallModelOptions walls;
};

// Whether a viscous term reads the walls' velocity (the adami walls' ghost velocity is then
// computed): the Newtonian stress or the artificial viscosity.
inline bool viscous_terms_read_walls(const SolverOptions& o) { return o.mu > 0.0 || o.artificial_viscosity > 0.0; }
// Whether the strain-rate sums under (16) are computed: the paper's stress reads them.
inline bool needs_strain_rate(const SolverOptions& o) { return o.mu > 0.0 && o.viscous_form == ViscousForm::stress; }

// Thrown when the state becomes unphysical; what() is the diagnosis.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StepReport {
  double dt;
  TimeStepLimit limit;
};

// The lists a step's search gives the particles of `store` (a boundary particle's holding only its
// fluid neighbours unless the density is by summation): for measures of a store no solver steps
// (a distributed run's gathered particles).
void search_neighbours(const ParticleStore& store, const SolverOptions& options, NeighbourList& list);

class Solver final : private StepServices {
 public:
  // Assembles the scheme and the passes and evaluates the initial state (the rates the first step
  // and the diagnostics need). Throws std::invalid_argument for a combination the physics does
  // not allow (summation density (18) on a free surface, say), with the reason.
  Solver(ParticleStore& store, SolverOptions options);
  // Continues from a checkpoint: `store` holds its particles (ParticleStore::persist), and the
  // solver's own state (time, step, counters, the integrator's and the refinement's memory) is
  // read from `state`, where persist() wrote it. Nothing is evaluated again: the next step is the
  // one the checkpointed run would have taken.
  Solver(ParticleStore& store, SolverOptions options, io::Archive& state);
  ~Solver() override;

  // Saves the solver's own state (a checkpoint's part, after the store's). `over_processes`: with
  // the counters (particles removed, split, what crossed each opening...) summed over the processes
  // when count_over_processes() was last called, so that the part a run over processes writes is
  // the whole run's, which a serial resume continues from.
  void persist(io::Archive& archive, bool over_processes = false);
  // The counters' sums over the processes (OwnParticles::sum), for persist(); every process calls it.
  void count_over_processes();

  // One time step, at most max_dt long (to land on output times). Throws SimulationError when a
  // value goes non-finite or a fluid particle leaves the domain; the store then holds the state
  // that failed the check.
  StepReport step(double max_dt = std::numeric_limits<double>::infinity());
  // One step of a length chosen elsewhere (the step a distributed run's processes agreed on), the
  // same way; not with time bins.
  StepReport step_of(StepReport report);

  double time() const { return time_; }
  // Steps so far; with time bins, coarse steps, and sub_steps() counts their sub-steps.
  std::size_t steps() const { return steps_; }
  std::size_t sub_steps() const { return sub_steps_; }
  // The particles' pair-pass evaluations so far, from the bins each coarse step set (a particle in
  // bin k is evaluated 2^k times a step; one woken into a finer bin mid-step, more).
  std::size_t particle_evaluations() const { return particle_evaluations_; }
  // Particles split and groups merged so far.
  std::size_t split_count() const { return split_count_; }
  std::size_t merge_count() const { return merge_count_; }
  // Neighbour searches since the solver was made (a resumed run's since it resumed): with a skin,
  // fewer than the steps.
  std::size_t searches() const { return searches_; }
  double neighbour_skin() const { return skinned_ ? skinned_->skin() : 0.0; }
  // A run over processes: the first `count` particles are this process's own from now on (the
  // distribution's exchange changed them), and the last step changed the own particles' set
  // (outlets, escapes), or not.
  void set_own_particles(std::size_t count) { options_.own.count = count; }
  // The distribution numbered the store anew between steps (a halo chosen again): time bins,
  // whose step starts from the lists, search again.
  void store_renumbered();
  std::size_t own_particles() const { return options_.own.of(store_.size()); }
  bool changed_particles() const { return changed_particles_; }
  // Fluid particles gone so far: into an outlet (drained), or escaped under EscapePolicy::remove,
  // and their mass (of this process's own, in a run over processes).
  std::size_t removed_at_outlets() const { return removed_at_outlets_; }
  std::size_t removed_escaped() const { return removed_escaped_; }
  // Drained: into an outlet or out through an open boundary (net of what came back).
  double drained_mass() const { return static_cast<double>(drained_mass_) + openings_.mass_out(); }
  // In through an open boundary.
  double inflow_mass() const { return openings_.mass_in(); }
  const OpenBoundaries& openings() const { return openings_; }
  double escaped_mass() const { return static_cast<double>(escaped_mass_); }
  const SolverOptions& options() const { return options_; }
  // The last search's lists; a wall or outlet particle's holds only its fluid neighbours unless
  // the density is by summation (build_neighbours).
  const NeighbourList& neighbours() const { return neighbours_; }
  // The stages of one step ("drift 1/2", "search", "evaluate forces", ...) and the passes of each
  // group ("forces: momentum(pressure, newtonian_stress)"), in order.
  std::vector<std::string> stage_names() const;
  std::vector<std::string> pass_names() const;
  std::string_view integrator_name() const { return scheme_.name(); }
  // How many supports deep a process's halo must be (distribution.hpp): a step's traversals of the
  // pairs run one after another, each reading its neighbours' results of the one before, so a
  // particle's step reads values from that many supports away; an open boundary's buffer reads the
  // fluid about its mirror point (OpenBoundaries::reach, at the present largest h); one more as a
  // margin for what moves (the distribution keeps a halo until a particle has moved half of it).
  std::size_t halo_depth() const;
  std::string_view neighbour_search_name() const { return search_->name(); }
  // The wall time of each part of the steps so far (a resumed run restores its earlier sessions').
  StepProfile& profile() { return profile_; }
  const StepProfile& profile() const { return profile_; }

 private:
  Solver(ParticleStore& store, SolverOptions options, io::Archive* resumed);
  template <class K>
  void assemble(const K& kernel);
  void build_neighbours(bool pilot = false);
  // Sorts the store into cell order at a step's first full search, every sort_interval steps.
  void sort_if_due(bool pilot);
  // The lists of the `listed` particles (empty: every particle's), kept with the skin if there is
  // one; the last form searches with this support.
  void build_neighbours(NeighbourList& list, bool pilot, std::span<const std::uint8_t> listed);
  void build_neighbours(NeighbourList& list, bool pilot, std::span<const std::uint8_t> listed, double support);
  StepReport step_in_bins(double max_dt);
  void check_state() const;
  template <class K>
  void refuse_summation_on_a_free_surface(const K& kernel) const;
  // Moves the outflow layers' particles with their outlet's velocity, the same way.
  void move_outflow_layers(double t0, double t1);
  void wrap_periodic();
  // Before StartDamping's end, the step's drag on the fluid's velocities.
  void damp_start(double dt);
  // Fluid in an outlet joins its outflow layer or is removed; outflow-layer particles past their
  // layer and fluid outside the domain (as EscapePolicy says) are removed. Returns whether any
  // particle was removed (the neighbour list is then rebuilt).
  bool drain_and_remove();

  // StepServices: what the scheme's stages ask of the solver.
  void search(bool pilot) override;
  void list_neighbours() override;
  void search_listed(std::span<const std::uint8_t> listed) override;
  void evaluate(PassGroup group) override;
  void move_boundaries(double t0, double t1) override;
  void shift(double dt) override;
  void shift_each(std::span<const double> steps) override;
  void change_particles() override;
  double own_time_step(std::size_t i) const override;
  bool refresh_halo() override;

  ParticleStore& store_;
  SolverOptions options_;
  double support_;
  std::unique_ptr<NeighbourSearch> search_;
  MovingWalls moving_walls_;
  OpenBoundaries openings_;
  Scheme scheme_;
  std::unique_ptr<PairGeometry> pairs_;  // before the passes: they refer to it
  PairColumns pair_columns_;             // what the passes read of their pairs
  std::vector<double> pilot_;            // AKDE's pilot density
  std::array<std::vector<std::unique_ptr<Pass>>, 6> groups_;  // by PassGroup
  std::unique_ptr<ParticleShifting> shifting_;
  std::unique_ptr<Refinement> refinement_;
  NeighbourList neighbours_;          // of every particle, from the last full search
  NeighbourList listed_neighbours_;   // time bins: of the particles a sub-step evaluates
  BoundaryLists boundary_lists_;
  // neighbour_skin: the lists filtered from candidates_, AKDE's pilot lists from pilot_candidates_
  std::optional<SkinnedLists> skinned_, pilot_skinned_;
  NeighbourList candidates_, pilot_candidates_;
  const NeighbourList* evaluated_ = &neighbours_;  // the lists the passes and the shift run over
  ParticleSteps particle_steps_;      // time bins: each particle's own step
  CellGrid sort_grid_;
  std::vector<std::uint8_t> remove_flag_;
  double time_ = 0.0;
  std::size_t steps_ = 0, sub_steps_ = 0, particle_evaluations_ = 0;
  bool sorted_this_step_ = true;  // the initial evaluation does not sort; step() does, every sort_interval steps
  bool changed_particles_ = false;
  std::size_t removed_at_outlets_ = 0, removed_escaped_ = 0;
  std::size_t split_count_ = 0, merge_count_ = 0, searches_ = 0;
  long double drained_mass_ = 0.0, escaped_mass_ = 0.0;  // wide, as the diagnostics' fluid mass
  // The counters summed over the processes (count_over_processes).
  struct Counts {
    std::size_t particle_evaluations = 0, removed_at_outlets = 0, removed_escaped = 0, split = 0, merged = 0;
    long double drained_mass = 0.0, escaped_mass = 0.0;
    std::vector<OpeningFlow> flows;
  } over_processes_;
  StepProfile profile_;
};

}  // namespace sph
