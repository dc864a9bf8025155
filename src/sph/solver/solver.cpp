#include "sph/solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>
#include <type_traits>
#include <variant>

#include "sph/boundary/adami_walls.hpp"
#include "sph/io/archive.hpp"
#include "sph/neighbours/periodic_search.hpp"
#include "sph/particles/parallel.hpp"
#include "sph/particles/spatial_sort.hpp"
#include "sph/physics/momentum.hpp"
#include "sph/physics/pair_geometry.hpp"
#include "sph/physics/pressure.hpp"
#include "sph/physics/rates.hpp"
#include "sph/physics/summation_density.hpp"
#include "sph/physics/terms/artificial_pressure_monaghan2000.hpp"
#include "sph/physics/terms/artificial_viscosity_monaghan1992.hpp"
#include "sph/physics/terms/continuity.hpp"
#include "sph/physics/terms/density_diffusion.hpp"
#include "sph/physics/terms/laminar_viscosity_morris1997.hpp"
#include "sph/physics/terms/newtonian_stress.hpp"
#include "sph/physics/terms/pressure_force.hpp"
#include "sph/physics/terms/repulsion_lennard_jones_monaghan1994.hpp"

namespace sph {

namespace {

constexpr int initial_grading_sweeps = 8;

// Calls make(terms...) with the engaged terms, in their order, as a list of types known at compile
// time: a pass is compiled for each combination a scene can ask for, so no pair loop tests a scene
// option. A term is either optional (std::optional: absent or there) or one of several that
// exclude each other (std::variant<std::monostate, A, B...>: none, A or B...), so no combination
// that no scene can ask for is compiled.
template <class Make, class... Chosen>
std::unique_ptr<Pass> with_engaged(const Make& make, std::tuple<Chosen...> chosen);
template <class Make, class... Chosen, class T, class... Rest>
std::unique_ptr<Pass> with_engaged(const Make& make, std::tuple<Chosen...> chosen, std::optional<T> next, Rest... rest);
template <class Make, class... Chosen, class... Alternatives, class... Rest>
std::unique_ptr<Pass> with_engaged(const Make& make, std::tuple<Chosen...> chosen,
                                   std::variant<std::monostate, Alternatives...> next, Rest... rest);

template <class Make, class... Chosen>
std::unique_ptr<Pass> with_engaged(const Make& make, std::tuple<Chosen...> chosen) {
  return std::apply(make, std::move(chosen));
}
template <class Make, class... Chosen, class T, class... Rest>
std::unique_ptr<Pass> with_engaged(const Make& make, std::tuple<Chosen...> chosen, std::optional<T> next, Rest... rest) {
  if (next) return with_engaged(make, std::tuple_cat(std::move(chosen), std::tuple<T>(std::move(*next))), std::move(rest)...);
  return with_engaged(make, std::move(chosen), std::move(rest)...);
}
template <class Make, class... Chosen, class... Alternatives, class... Rest>
std::unique_ptr<Pass> with_engaged(const Make& make, std::tuple<Chosen...> chosen,
                                   std::variant<std::monostate, Alternatives...> next, Rest... rest) {
  return std::visit(
      [&](auto& term) {
        using T = std::decay_t<decltype(term)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          return with_engaged(make, std::move(chosen), std::move(rest)...);
        else
          return with_engaged(make, std::tuple_cat(std::move(chosen), std::tuple<T>(std::move(term))), std::move(rest)...);
      },
      next);
}

template <class T>
std::optional<T> engaged_if(bool on, T term) {
  return on ? std::optional<T>(std::move(term)) : std::nullopt;
}

// The density diffusion a scene chose, Molteni's or Fourtakas', or none.
using DensityDiffusionTerm = std::variant<std::monostate, DensityDiffusion<false>, DensityDiffusion<true>>;

// The rates pass of the given terms; none when no term is enabled.
std::unique_ptr<Pass> rates_pass(const PairGeometry& pairs, std::optional<Continuity> continuity,
                                 std::optional<StrainRate> strain, DensityDiffusionTerm diffusion) {
  return with_engaged(
      [&](auto... terms) -> std::unique_ptr<Pass> {
        if constexpr (sizeof...(terms) == 0) return nullptr;
        else return std::make_unique<RatesPass<decltype(terms)...>>(pairs, std::move(terms)...);
      },
      std::tuple<>{}, std::move(continuity), std::move(strain), std::move(diffusion));
}

std::unique_ptr<Pass> rates_pass(const SolverOptions& o, const PairGeometry& pairs, bool strain_rate) {
  const auto& diffusion = o.density_diffusion;
  const bool continuity = o.density == DensityForm::continuity;
  DensityDiffusionTerm diffusion_term;
  if (diffusion && diffusion->form == DensityDiffusionForm::molteni) {
    DensityDiffusion<false> molteni;
    molteni.delta = diffusion->delta;
    molteni.c0 = o.eos.c0;
    diffusion_term = molteni;
  }
  if (diffusion && diffusion->form == DensityDiffusionForm::fourtakas) {
    DensityDiffusion<true> fourtakas;
    fourtakas.delta = diffusion->delta;
    fourtakas.c0 = o.eos.c0;
    const double hydrostatic = o.eos.rho0 / (o.eos.c0 * o.eos.c0);
    fourtakas.hydrostatic_x = hydrostatic * o.gravity_x;
    fourtakas.hydrostatic_y = hydrostatic * o.gravity_y;
    diffusion_term = fourtakas;
  }
  const bool adami = o.walls.model == WallModel::adami;
  Continuity continuity_term;
  continuity_term.wall_density_rate = !adami;
  StrainRate strain;
  strain.ghost_walls = adami;
  return rates_pass(pairs, engaged_if(continuity, continuity_term), engaged_if(strain_rate, strain), diffusion_term);
}

std::unique_ptr<Pass> momentum_pass(const SolverOptions& o, const PairGeometry& pairs) {
  const auto& ap = o.artificial_pressure;
  const auto& lj = o.repulsion;
  ArtificialPressure pressure_correction;
  if (ap) {
    pressure_correction.eps = ap->eps;
    pressure_correction.eps_positive = ap->eps_positive;
    pressure_correction.n = ap->n;
  }
  // Repulsion from walls only, or between fluid particles too: one form or the other, or none.
  std::variant<std::monostate, LennardJonesRepulsion<false>, LennardJonesRepulsion<true>> repulsion;
  const auto set_up = [&](auto term) {
    term.strength = lj->beta * lj->v_max * lj->v_max;
    term.r0_over_dp = lj->r0_over_dp;
    term.n1 = lj->n1;
    term.n2 = lj->n2;
    term.rho0 = o.eos.rho0;
    return term;
  };
  if (lj && !lj->fluid_pairs) repulsion = set_up(LennardJonesRepulsion<false>{});
  if (lj && lj->fluid_pairs) repulsion = set_up(LennardJonesRepulsion<true>{});
  // The viscous force: the paper's stress (16), Morris' laminar term, or none.
  std::variant<std::monostate, NewtonianStressForce, LaminarViscosity> viscous;
  if (o.mu > 0.0 && o.viscous_form == ViscousForm::stress) {
    NewtonianStressForce newtonian;
    newtonian.mu = o.mu;
    viscous = newtonian;
  }
  if (o.mu > 0.0 && o.viscous_form == ViscousForm::morris) {
    LaminarViscosity laminar;
    laminar.mu = o.mu;
    laminar.ghost_walls = o.walls.model == WallModel::adami;
    viscous = laminar;
  }
  ArtificialViscosity viscosity;
  viscosity.alpha = o.artificial_viscosity;
  viscosity.c0 = o.eos.c0;
  viscosity.ghost_walls = o.walls.model == WallModel::adami;
  return with_engaged(
      [&](auto... terms) -> std::unique_ptr<Pass> {
        return std::make_unique<MomentumPass<decltype(terms)...>>(pairs, Vec2{o.gravity_x, o.gravity_y}, std::move(terms)...);
      },
      std::tuple<PressureForce>{}, viscous, engaged_if(o.artificial_viscosity > 0.0, viscosity),
      engaged_if(ap.has_value(), pressure_correction), repulsion);
}

Periodicity periodicity_of(const Domain& d) {
  return {d.periodic_x ? d.x_max - d.x_min : 0.0, d.periodic_y ? d.y_max - d.y_min : 0.0};
}

// The chosen backend, wrapped for the periodic axes if there are any.
std::unique_ptr<NeighbourSearch> make_search(const SolverOptions& o) {
  std::unique_ptr<NeighbourSearch> search = make_neighbour_search(o.neighbour_backend);
  const Domain& d = o.domain;
  if (!d.periodic_x && !d.periodic_y) return search;
  return std::make_unique<PeriodicSearch>(
      std::move(search), PeriodicBox{d.x_min, d.periodic_x ? d.x_max - d.x_min : 0.0, d.y_min,
                                     d.periodic_y ? d.y_max - d.y_min : 0.0});
}

SchemeOptions scheme_options(const SolverOptions& o) {
  const SmoothingLengthForm h = o.smoothing_length.form;
  SchemeOptions s;
  s.continuity = o.density == DensityForm::continuity;
  s.wall_density_floor = o.eos.rho0;
  s.integrate_smoothing_length = h == SmoothingLengthForm::rate;
  s.smoothing_length_from_state =
      h == SmoothingLengthForm::density || h == SmoothingLengthForm::mass || h == SmoothingLengthForm::akde;
  s.pilot_density = h == SmoothingLengthForm::akde;
  s.density_filter_interval = o.shepard_interval;
  s.shifting = o.shifting.has_value();
  s.time_bins = o.time_bins.has_value();
  return s;
}

}  // namespace

std::array<double, 2> OutletOptions::velocity_at(double t) const {
  if (!velocity) return {0.0, 0.0};
  const double f = ramp > 0.0 && t < ramp ? t / ramp : 1.0;
  return {f * (*velocity)[0], f * (*velocity)[1]};
}

DensityForm parse_density_form(std::string_view name) {
  if (name == "continuity") return DensityForm::continuity;
  if (name == "summation") return DensityForm::summation;
  throw std::invalid_argument("unknown density form '" + std::string(name) + "' (choose continuity or summation)");
}

ViscousForm parse_viscous_form(std::string_view name) {
  if (name == "stress") return ViscousForm::stress;
  if (name == "morris") return ViscousForm::morris;
  throw std::invalid_argument("unknown viscous form '" + std::string(name) + "' (choose stress or morris)");
}

std::string_view to_string(ViscousForm form) { return form == ViscousForm::stress ? "stress" : "morris"; }

std::string_view to_string(DensityForm form) { return form == DensityForm::continuity ? "continuity" : "summation"; }

template <class K>
void Solver::assemble(const K& kernel) {
  const SolverOptions& o = options_;
  const Periodicity periodicity = periodicity_of(o.domain);
  const bool periodic = o.domain.periodic_x || o.domain.periodic_y;
  const auto group = [&](PassGroup g) -> auto& { return groups_[static_cast<std::size_t>(g)]; };
  if (periodic)
    pairs_ = std::make_unique<KernelPairGeometry<K, true>>(kernel, periodicity, o.eos.rho0, o.pair_data);
  else
    pairs_ = std::make_unique<KernelPairGeometry<K, false>>(kernel, periodicity, o.eos.rho0, o.pair_data);
  const PairGeometry& pairs = *pairs_;

  const SmoothingLengthOptions& h = o.smoothing_length;
  if (h.form == SmoothingLengthForm::akde) {
    if (periodic)
      group(PassGroup::pilot_density).push_back(std::make_unique<AkdePilotDensityPass<K, true>>(kernel, periodicity, pilot_));
    else
      group(PassGroup::pilot_density).push_back(std::make_unique<AkdePilotDensityPass<K, false>>(kernel, periodicity, pilot_));
    group(PassGroup::smoothing_length).push_back(std::make_unique<AkdeSmoothingLengthPass>(h.k, h.eps, pilot_, options_.own));
  }
  if (h.form == SmoothingLengthForm::density || h.form == SmoothingLengthForm::mass)
    group(PassGroup::smoothing_length).push_back(std::make_unique<DensitySmoothingLengthPass>(h.form, h.K, o.eos.rho0));
  if (o.shepard_interval > 0) group(PassGroup::density_filter).push_back(std::make_unique<ShepardFilterPass<K>>(kernel, pairs));

  if (o.density == DensityForm::summation)
    group(PassGroup::density).push_back(std::make_unique<SummationDensityPass<K>>(kernel, pairs, o.eos.rho0));
  const bool adami = o.walls.model == WallModel::adami;
  if (adami && viscous_terms_read_walls(o))
    group(PassGroup::density).push_back(std::make_unique<WallGhostVelocityPass>(pairs, o.walls.slip));
  if (auto rates = rates_pass(o, pairs, needs_strain_rate(o))) group(PassGroup::density).push_back(std::move(rates));
  group(PassGroup::forces).push_back(std::make_unique<PressurePass>(o.eos));
  if (adami)
    group(PassGroup::forces).push_back(
        std::make_unique<WallPressurePass>(pairs, o.eos, std::array<double, 2>{o.gravity_x, o.gravity_y}, moving_walls_));
  group(PassGroup::forces).push_back(momentum_pass(o, pairs));
  // The density rate of the kicked velocity, for a scheme that drifts the density after the kick.
  if (scheme_.evaluates(PassGroup::density_rate)) group(PassGroup::density_rate).push_back(rates_pass(o, pairs, false));

  if (o.shifting) {
    if (o.shifting->R > 0.0)
      shifting_ = std::make_unique<LindShifting<true>>(pairs, *o.shifting, o.eos.rho0);
    else
      shifting_ = std::make_unique<LindShifting<false>>(pairs, *o.shifting, o.eos.rho0);
  }

  // What the search captures for the pairs: the union of the columns the passes read.
  pair_columns_ = shifting_ ? shifting_->columns() : PairColumns{};
  for (const auto& passes : groups_)
    for (const auto& pass : passes) pair_columns_ = pair_columns_ | pass->columns();
}

Solver::Solver(ParticleStore& store, SolverOptions options) : Solver(store, std::move(options), nullptr) {}

Solver::Solver(ParticleStore& store, SolverOptions options, io::Archive& state) : Solver(store, std::move(options), &state) {}

Solver::Solver(ParticleStore& store, SolverOptions options, io::Archive* resumed)
    : store_(store),
      options_(std::move(options)),
      support_(kernel_support(options_.kernel)),
      search_(make_search(options_)),
      moving_walls_(options_.wall_motions),
      openings_(options_.openings, options_.kernel, options_.eos),
      scheme_(options_.integrator, scheme_options(options_)) {
  scheme_.enable_fields(store_);
  if (options_.time_bins) {
    const SchemeOptions scheme = scheme_options(options_);
    if (!scheme.continuity)
      throw std::invalid_argument("time_bins need density: continuity (a summation (18) would mix particles' densities "
                                  "of different times)");
    if (scheme.smoothing_length_from_state)
      throw std::invalid_argument("time_bins need h fixed or integrated by (26) (smoothing_length: rate): (24), (25) "
                                  "and AKDE set every particle's h at each search, also of particles between their steps");
    if (options_.time_bins->bins < 1 || options_.time_bins->bins > most_time_bins)
      throw std::invalid_argument("time_bins.bins is " + std::to_string(options_.time_bins->bins) +
                                  "; choose 1 to " + std::to_string(most_time_bins) + " bins (steps of dt down to dt / " +
                                  std::to_string(1 << (most_time_bins - 1)) + ")");
    store_.enable(OptionalField::time_bin);
  }
  if (options_.neighbour_skin > 0.0) {
    skinned_.emplace(options_.neighbour_skin, periodicity_of(options_.domain));
    pilot_skinned_ = skinned_;
  }
  if (needs_strain_rate(options_)) store_.enable(OptionalField::strain_rate);
  if (options_.shifting) store_.enable(OptionalField::shift);
  if (options_.walls.model == WallModel::adami && viscous_terms_read_walls(options_)) store_.enable(OptionalField::viscous_velocity);
  if (options_.smoothing_length.form != SmoothingLengthForm::fixed) {
    store_.enable(OptionalField::reference_smoothing_length);
    if (!resumed) store_.h0 = store_.h;
  }
  std::visit([&](const auto& k) { assemble(k); }, options_.kernel);
  options_.time_step.mu = options_.mu;
  options_.time_step.artificial_viscosity = options_.artificial_viscosity;
  try {
    check_state();
  } catch (const SimulationError& e) {  // restored: no step can have left it so
    if (!resumed) throw;
    resumed->refuse(std::string("particles that no step leaves: ") + e.what());
  }
  if (options_.refinement) {
    const Domain domain = options_.domain;
    refinement_ = std::make_unique<Refinement>(*options_.refinement, options_.kernel, options_.eos.rho0,
                                               periodicity_of(domain),
                                               [domain](double x, double y) { return domain.contains(x, y); });
  }
  if (resumed) {
    persist(*resumed);
    search(false);  // neighbours() of the restored particles; a step searches again before it uses them
    profile_ = StepProfile{};
    return;
  }
  if (refinement_) {
    // The initial state refined as the criteria ask, one level a pass.
    for (int level = 0; level < options_.refinement->max_level; ++level) {
      build_neighbours();
      const std::size_t split = refinement_->split(store_, neighbours_, options_.own);
      refinement_->place_daughters(store_, options_.own);
      split_count_ += split;
      if (options_.own.total(static_cast<double>(split)) == 0.0) break;  // on every process at once
      wrap_periodic();
    }
    // The band laid whole before the first step: a sweep reaches a kernel radius further, and the
    // band is a few of them wide.
    build_neighbours();
    refinement_->grade_smoothing_length(store_, neighbours_, initial_grading_sweeps);
  }
  openings_.move(store_, 0.0, 0.0);  // the buffers' state at t = 0, prescribed or extrapolated
  scheme_.evaluate_initial_state(store_, *this);
  profile_ = StepProfile{};  // the profile is of the steps
  if (options_.density == DensityForm::summation)
    std::visit([&](const auto& k) { refuse_summation_on_a_free_surface(k); }, options_.kernel);
}

Solver::~Solver() = default;

void Solver::count_over_processes() {
  const OwnParticles& own = options_.own;
  const auto total = [&](auto count) { return static_cast<decltype(count)>(own.total(static_cast<double>(count))); };
  over_processes_ = {total(particle_evaluations_), total(removed_at_outlets_), total(removed_escaped_), total(split_count_),
                     total(merge_count_), total(drained_mass_), total(escaped_mass_), openings_.flows()};
  for (OpeningFlow& f : over_processes_.flows) f = {total(f.mass_in), total(f.mass_out), total(f.particles_in), total(f.particles_out)};
}

void Solver::persist(io::Archive& archive, bool over_processes) {
  archive.section("solver");
  if (over_processes && !archive.loading()) {
    Counts c = over_processes_;
    archive(time_, steps_, sub_steps_, c.particle_evaluations, c.removed_at_outlets, c.removed_escaped, c.split, c.merged,
            c.drained_mass, c.escaped_mass);
  } else {
    archive(time_, steps_, sub_steps_, particle_evaluations_, removed_at_outlets_, removed_escaped_, split_count_, merge_count_,
            drained_mass_, escaped_mass_);
  }
  if (archive.loading() && !(std::isfinite(time_) && time_ >= 0.0 && std::isfinite(drained_mass_) && std::isfinite(escaped_mass_)))
    archive.refuse("the time " + std::to_string(time_) + " s and drained masses " + std::to_string(drained_mass_) + ", " +
                   std::to_string(escaped_mass_));
  scheme_.persist(archive);
  moving_walls_.persist(archive);
  if (!openings_.empty()) openings_.persist(archive, over_processes ? &over_processes_.flows : nullptr);
  if (refinement_) refinement_->persist(archive);
}

template <class K>
void Solver::refuse_summation_on_a_free_surface(const K& kernel) const {
  const ParticleStore& s = store_;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    const double sum = kernel_sum(kernel, s, neighbours_, *pairs_, i);
    if (sum >= 0.95) continue;
    std::ostringstream os;
    os.precision(3);
    os << "density: summation (18) needs every fluid particle's kernel to be full of neighbours, but fluid "
          "particle id "
       << s.id[i] << " at (" << s.x[i] << ", " << s.y[i] << ") has a kernel sum sum_j m_j/rho_j W_ij of " << sum
       << " (1 when full): the scene has a free surface (or a gap at a wall), where (18) underestimates the density "
          "by up to a half and the pressure pulls the surface apart. Use density: continuity, with "
          "shepard_filter to reinitialise it by a normalised summation every few steps.";
    throw std::invalid_argument(os.str());
  }
}

std::vector<std::string> Solver::stage_names() const {
  std::vector<std::string> names;
  if (options_.time_bins && options_.integrator == IntegratorKind::leapfrog) {  // binned_leapfrog.cpp
    names = {"each sub-step: leapfrog_kick (the particles starting a step)", "leapfrog_drift 1/2^depth"};
    if (options_.shifting) names.emplace_back("shift (the particles starting a step)");
    names.insert(names.end(), {"leapfrog_predict (all)", "search (the particles ending a step)", "evaluate density",
                               "evaluate forces", "at the coarse step's end: change_particles, search (all)"});
    if (options_.shepard_interval > 0)
      names.push_back("evaluate density_filter every " + std::to_string(options_.shepard_interval) + " steps");
    return names;
  }
  if (options_.time_bins) {  // binned_verlet.cpp
    names = {"each half sub-step: drift 1/2^(depth+1), drift_density 1/2^(depth+1) (all)",
             "search (the particles at their step's midpoint)", "evaluate density", "drift_density to the midpoint",
             "evaluate forces", "kick", "evaluate density_rate"};
    if (options_.shifting) names.emplace_back("shift (the particles at their step's midpoint)");
    names.emplace_back("at the coarse step's end: list (all), change_particles");
    if (options_.shepard_interval > 0)
      names.push_back("evaluate density_filter every " + std::to_string(options_.shepard_interval) + " steps");
    names.emplace_back("one bin: the Verlet step");
    return names;
  }
  for (const Stage& stage : scheme_.stages()) names.push_back(stage_name(stage));
  return names;
}

std::size_t Solver::halo_depth() const {
  std::size_t traversals = 0;
  for (const Stage& stage : scheme_.stages()) {
    if (stage.kind == StageKind::shift) ++traversals;
    if (stage.kind != StageKind::evaluate) continue;
    for (const auto& pass : groups_[static_cast<std::size_t>(stage.group)]) traversals += pass->reads_neighbours() ? 1 : 0;
  }
  // A buffer particle's state, extrapolated, reads the fluid around its mirror point.
  const double h_max = store_.empty() ? 0.0 : *std::max_element(store_.h.begin(), store_.h.end());
  const double reach = openings_.reach(h_max);
  const auto openings = static_cast<std::size_t>(reach > 0.0 ? std::ceil(reach / (support_ * h_max)) : 0.0);
  // A split or a merge is chosen from what its criteria read about the particle (Refinement::reach).
  const auto refinement = static_cast<std::size_t>(refinement_ ? std::ceil(refinement_->reach(h_max) / (support_ * h_max)) : 0.0);
  return traversals + openings + refinement + 1;
}

void search_neighbours(const ParticleStore& store, const SolverOptions& options, NeighbourList& list) {
  make_search(options)->build(SearchInput{store.x, store.y, store.h, kernel_support(options.kernel), {}}, list);
  if (options.density != DensityForm::summation) drop_boundary_pairs(store, list);
}

std::vector<std::string> Solver::pass_names() const {
  std::vector<std::string> names;
  for (std::size_t g = 0; g < groups_.size(); ++g)
    for (const auto& pass : groups_[g])
      names.push_back(std::string(to_string(static_cast<PassGroup>(g))) + ": " + std::string(pass->name()));
  if (shifting_) names.emplace_back(options_.shifting->R > 0.0 ? "shift: lind_shifting(tensile)" : "shift: lind_shifting");
  if (refinement_) names.emplace_back(options_.refinement->merge ? "change_particles: split, merge" : "change_particles: split");
  return names;
}

void Solver::build_neighbours(bool pilot) { build_neighbours(neighbours_, pilot, {}); }

void Solver::build_neighbours(NeighbourList& list, bool pilot, std::span<const std::uint8_t> listed) {
  if (!skinned_) return build_neighbours(list, pilot, listed, support_);
  // AKDE's pilot lists (of h0) and the lists of h are kept apart; the candidates are every
  // particle's, whichever a sub-step of the time bins lists.
  SkinnedLists& kept = pilot ? *pilot_skinned_ : *skinned_;
  NeighbourList& candidates = pilot ? pilot_candidates_ : candidates_;
  const SearchInput now{store_.x, store_.y, pilot ? store_.h0 : store_.h, support_, listed};
  if (!kept.hold(now, store_.id)) {  // a NaN position holds nothing: the search names it
    build_neighbours(candidates, pilot, {}, kept.candidate_support(support_));
    kept.searched(now, store_.id);
  }
  kept.filter(now, candidates, list);
}

void Solver::build_neighbours(NeighbourList& list, bool pilot, std::span<const std::uint8_t> listed, double support) {
  // Only summation density (18) reads a pair of two boundary particles (boundary_lists.hpp), so the
  // search lists the fluid and the walls take the fluid that lists them: a tank's walls stand
  // mostly above the water. A search for some particles (time bins) keeps every particle's fluid
  // neighbours, listed or not, so it searches its own and drops the boundary pairs.
  const bool boundaries_from_fluid = options_.density != DensityForm::summation && listed.empty();
  if (boundaries_from_fluid) listed = boundary_lists_.fluid(store_);
  ++searches_;
  try {
    search_->build(SearchInput{store_.x, store_.y, pilot ? store_.h0 : store_.h, support, listed}, list);
  } catch (const std::invalid_argument& e) {
    throw SimulationError("at t = " + std::to_string(time_) + " s (step " + std::to_string(steps_) + "): " + e.what());
  }
  if (boundaries_from_fluid) {
    boundary_lists_.complete(store_, list);
  } else if (options_.density != DensityForm::summation) {
    drop_boundary_pairs(store_, list);
  }
}

void Solver::sort_if_due(bool pilot) {
  // Re-sort the store into cell order, so that neighbours are near in memory and the pair loops
  // walk it forwards. The cell order, not a backend's own search order, keeps runs with
  // different backends bitwise identical.
  if (sorted_this_step_ || options_.sort_interval <= 0 || steps_ % static_cast<std::size_t>(options_.sort_interval) != 0) return;
  profile_.time(StepProfile::sort, [&] {
    const std::vector<double>& h = pilot ? store_.h0 : store_.h;
    const double h_min = *std::min_element(h.begin(), h.end());  // the linked-cell search's cells
    sort_by_cell(store_, support_ * h_min, sort_grid_);
  });
  sorted_this_step_ = true;
}

void Solver::list_neighbours() {
  sort_if_due(false);
  profile_.time(StepProfile::neighbours, [&] { build_neighbours(); });
}

void Solver::search(bool pilot) {
  sort_if_due(pilot);
  profile_.time(StepProfile::neighbours, [&] { build_neighbours(pilot); });
  if (pilot) return;
  profile_.time(StepProfile::pair_state, [&] { pairs_->capture(store_, neighbours_, pair_columns_); });
  evaluated_ = &neighbours_;
}

void Solver::search_listed(std::span<const std::uint8_t> listed) {
  profile_.time(StepProfile::neighbours, [&] { build_neighbours(listed_neighbours_, false, listed); });
  profile_.time(StepProfile::pair_state, [&] { pairs_->capture(store_, listed_neighbours_, pair_columns_); });
  evaluated_ = &listed_neighbours_;
}

void Solver::evaluate(PassGroup group) {
  for (auto& pass : groups_[static_cast<std::size_t>(group)]) pass->run(store_, *evaluated_);
}

void Solver::move_boundaries(double t0, double t1) {
  moving_walls_.move(store_, t0, t1);
  move_outflow_layers(t0, t1);
  openings_.move(store_, t0, t1);
  wrap_periodic();
}

void Solver::shift(double dt) {
  shifting_->apply(store_, *evaluated_, dt);
  wrap_periodic();
}

void Solver::shift_each(std::span<const double> steps) {
  shifting_->apply(store_, *evaluated_, 0.0, steps);
  wrap_periodic();
}

void Solver::change_particles() {
  bool changed = false;
  if (refinement_) {
    // Binned leapfrog: the criteria read the particles where they are, not where the coarse
    // step's search found them (over processes, a halo chosen mid-step has renumbered those
    // lists). Binned Verlet has just listed them (list_neighbours).
    if (options_.time_bins && options_.integrator == IntegratorKind::leapfrog) build_neighbours();
    const std::size_t before = store_.size();
    const std::size_t split = refinement_->split(store_, neighbours_, options_.own);
    const std::size_t merged = refinement_->merge(store_, neighbours_, options_.own);
    refinement_->place_daughters(store_, options_.own);
    split_count_ += split;
    merge_count_ += merged;
    changed = store_.size() != before || split + merged > 0;  // over processes, a halo's copies split and merge too
    if (changed) wrap_periodic();  // a merged particle sits at its group's centre of mass
  }
  changed = drain_and_remove() || changed;
  changed = openings_.exchange(store_, options_.own) || changed;
  // The band's sweep below reads the lists: searched again where any process changed its set.
  if (refinement_) changed = options_.own.total(changed ? 1.0 : 0.0) > 0.0;
  changed_particles_ = changed;
  if (changed) build_neighbours();  // one rebuild, so that neighbours() matches the store
  // The next step's search sees the band's h; this step's pairs were those of the h before.
  if (refinement_) refinement_->grade_smoothing_length(store_, neighbours_);
}

StepReport Solver::step(double max_dt) {
  if (options_.time_bins) return step_in_bins(max_dt);
  TimeStepChoice choice{0.0, TimeStepLimit::fixed};
  profile_.time(StepProfile::time_step, [&] { choice = choose_time_step(store_, options_.time_step, options_.eos); });
  StepReport report{choice.dt, choice.limit};
  if (max_dt < report.dt) report = {max_dt, TimeStepLimit::output};
  return step_of(report);
}

StepReport Solver::step_of(StepReport report) {
  if (options_.time_bins) throw std::logic_error("Solver::step_of: time bins choose their own steps");
  if (!(report.dt > 0.0) || !std::isfinite(report.dt)) {
    std::ostringstream os;
    os << "time step became " << report.dt << " (limit: " << to_string(report.limit) << ") at t = " << time_;
    throw SimulationError(os.str());
  }
  sorted_this_step_ = false;
  scheme_.step(store_, time_, report.dt, steps_, *this, profile_);
  damp_start(report.dt);
  time_ += report.dt;
  ++steps_;
  ++sub_steps_;
  particle_evaluations_ += store_.size();
  profile_.time(StepProfile::check, [&] { check_state(); });
  return report;
}

double Solver::own_time_step(std::size_t i) const { return particle_time_step(store_, i, options_.time_step, options_.eos); }

bool Solver::refresh_halo() { return options_.own.refresh && options_.own.refresh(store_, options_.own.count); }

void Solver::store_renumbered() {
  if (options_.time_bins) search(false);
}

StepReport Solver::step_in_bins(double max_dt) {
  BinChoice bins;
  profile_.time(StepProfile::time_step, [&] {
    particle_time_steps(store_, options_.time_step, options_.eos, particle_steps_, own_particles());
    bins = assign_time_bins(store_, particle_steps_, neighbours_, *options_.time_bins, max_dt, options_.own);
  });
  if (!(bins.dt > 0.0) || !std::isfinite(bins.dt)) {
    std::ostringstream os;
    os << "time step became " << bins.dt << " (limit: " << to_string(bins.limit) << ") at t = " << time_;
    throw SimulationError(os.str());
  }
  sorted_this_step_ = false;
  for (std::size_t i = 0; i < own_particles(); ++i) particle_evaluations_ += std::size_t{1} << store_.bin[i];
  scheme_.step_in_bins(store_, time_, bins, steps_, *this, profile_);
  damp_start(bins.dt);
  time_ += bins.dt;
  ++steps_;
  sub_steps_ += std::size_t{1} << bins.depth;
  profile_.time(StepProfile::check, [&] { check_state(); });
  return {bins.dt, bins.limit};
}

void Solver::damp_start(double dt) {
  if (!options_.start_damping || time_ >= options_.start_damping->until) return;
  const double factor = std::exp(-dt / options_.start_damping->time_scale);
  ParticleStore& s = store_;
  const bool staggered = s.enabled(OptionalField::staggered);  // the leapfrog's v^{n+1/2}, which its kick carries on
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (s.kind[i] != ParticleKind::fluid) return;
    s.vx[i] *= factor;
    s.vy[i] *= factor;
    if (!staggered) return;
    s.vx_half[i] *= factor;
    s.vy_half[i] *= factor;
  });
}

void Solver::wrap_periodic() {
  const Domain& d = options_.domain;
  if (!d.periodic_x && !d.periodic_y) return;
  ParticleStore& s = store_;
  const double lx = d.x_max - d.x_min, ly = d.y_max - d.y_min;
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (d.periodic_x) s.x[i] -= lx * std::floor((s.x[i] - d.x_min) / lx);
    if (d.periodic_y) s.y[i] -= ly * std::floor((s.y[i] - d.y_min) / ly);
  });
}

void Solver::move_outflow_layers(double t0, double t1) {
  ParticleStore& s = store_;
  for (const OutletOptions& outlet : options_.outlets) {
    if (!outlet.velocity) continue;
    const Rectangle& r = outlet.region;
    const auto in_layer = [&](std::size_t i) { return s.kind[i] == ParticleKind::outlet && contains(r, {s.x[i], s.y[i]}); };
    // The share of the layer the fluid fills: below 1 where the jet has contracted (a sharp-edged
    // slot's contraction coefficient is pi / (pi + 2) = 0.61, Kirchhoff).
    double mass = 0.0;
    for (std::size_t i = 0; i < own_particles(); ++i)
      if (in_layer(i)) mass += s.m[i];
    mass = options_.own.total(mass);
    const double filled = mass / (options_.eos.rho0 * r.width() * r.height());
    const double speed_up = 1.0 / std::clamp(filled, min_outflow_layer_fill, 1.0);
    const std::array<double, 2> mid = outlet.velocity_at(0.5 * (t0 + t1)), end = outlet.velocity_at(t1);
    const double dt = t1 - t0;
    parallel_for_particles(s.size(), [&](std::size_t i) {
      if (!in_layer(i)) return;
      s.x[i] += dt * speed_up * mid[0];
      s.y[i] += dt * speed_up * mid[1];
      s.vx[i] = speed_up * end[0];
      s.vy[i] = speed_up * end[1];
    });
  }
}

bool Solver::drain_and_remove() {
  const Domain& domain = options_.domain;
  const EscapePolicy policy = options_.escaped;
  if (options_.outlets.empty() && policy == EscapePolicy::stop) return false;
  const auto removed_as_escaped = [&](double x, double y) {
    return policy == EscapePolicy::remove ? !domain.contains(x, y) : policy == EscapePolicy::remove_splashes && domain.thrown_over_walls(x, y);
  };
  ParticleStore& s = store_;
  const std::size_t n = own_particles();  // another process's copies are its to change
  remove_flag_.assign(s.size(), 0);
  std::size_t drained = 0, escaped = 0, removed = 0;
  const auto outlet_at = [&](std::size_t i) -> const OutletOptions* {
    for (const OutletOptions& outlet : options_.outlets)
      if (contains(outlet.region, {s.x[i], s.y[i]})) return &outlet;
    return nullptr;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] == ParticleKind::wall) continue;
    const OutletOptions* outlet = outlet_at(i);
    if (s.kind[i] == ParticleKind::outlet) {  // an outflow layer's particle, gone once past its layer
      if (!outlet) remove_flag_[i] = 1, ++removed;
      continue;
    }
    if (outlet) {
      drained_mass_ += s.m[i];
      ++drained;
      if (outlet->velocity) {  // joins the layer, at its velocity
        s.kind[i] = ParticleKind::outlet;
        const auto [vx, vy] = outlet->velocity_at(time_);
        s.vx[i] = vx;
        s.vy[i] = vy;
      } else {
        remove_flag_[i] = 1, ++removed;
      }
    } else if (removed_as_escaped(s.x[i], s.y[i])) {
      remove_flag_[i] = 1, ++removed;
      escaped_mass_ += s.m[i];
      ++escaped;
    }
  }
  removed_at_outlets_ += drained;
  removed_escaped_ += escaped;
  if (removed == 0) return false;  // fluid that joined a layer changed its kind, not the set
  s.remove_if_flagged(remove_flag_);
  if (options_.own.count != OwnParticles{}.count) options_.own.count -= removed;  // the copies follow the own
  return true;
}

void Solver::check_state() const {
  const ParticleStore& s = store_;
  const std::size_t n = s.size();
  const Domain& d = options_.domain;
  bool ok = true;
#pragma omp parallel for reduction(&& : ok) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && std::isfinite(s.vx[i]) &&
                        std::isfinite(s.vy[i]) && std::isfinite(s.rho[i]) && s.rho[i] > 0.0;
    ok = ok && finite && (s.kind[i] != ParticleKind::fluid || d.contains(s.x[i], s.y[i]));
  }
  if (ok) return;
  // Name the first offender.
  for (std::size_t i = 0; i < n; ++i) {
    std::ostringstream os;
    os.precision(6);
    os << "at t = " << time_ << " s (step " << steps_ << "): particle id " << s.id[i] << " ("
       << to_string(s.kind[i]) << ") at (" << s.x[i] << ", " << s.y[i] << ")";
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]) ||
        !std::isfinite(s.rho[i])) {
      os << " has a non-finite value: v = (" << s.vx[i] << ", " << s.vy[i] << "), rho = " << s.rho[i];
      throw SimulationError(os.str());
    }
    if (!(s.rho[i] > 0.0)) {
      os << " has non-positive density " << s.rho[i];
      throw SimulationError(os.str());
    }
    if (s.kind[i] == ParticleKind::fluid && !d.contains(s.x[i], s.y[i])) {
      os << " left the domain [" << d.x_min << ", " << d.x_max << "] x [" << d.y_min << ", " << d.y_max << "]: ";
      if (!std::isfinite(d.walls_top))
        os << "fluid left a domain no wall closes";
      else if (d.thrown_over_walls(s.x[i], s.y[i]))
        os << "fluid thrown over the walls (above their top, y = " << d.walls_top
           << "; domain.escaped: remove_splashes removes such spray)";
      else
        os << "fluid escaped through a wall";
      throw SimulationError(os.str());
    }
  }
}

}  // namespace sph
