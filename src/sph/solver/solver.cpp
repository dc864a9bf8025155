#include "sph/solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "sph/neighbours/periodic_search.hpp"
#include "sph/particles/parallel.hpp"
#include "sph/particles/spatial_sort.hpp"
#include "sph/physics/pair_table.hpp"
#include "sph/physics/momentum.hpp"
#include "sph/physics/pressure.hpp"
#include "sph/physics/rates.hpp"
#include "sph/physics/summation_density.hpp"

namespace sph {

namespace {

// Turns a run-time switch into a compile-time one: f(std::true_type{}) or f(std::false_type{}).
template <class F>
auto with_flag(bool flag, F&& f) {
  return flag ? f(std::true_type{}) : f(std::false_type{});
}

// The pipeline for one kernel type K. Only the pair-table and summation passes see the kernel;
// the others read the per-pair separations and gradient factors from the table. The density and
// its rates come first, the pressure and forces after them (from `first_force`): the integrator
// may drift the density in between, and again after the kick (`drifts_after_kick`).
template <class K>
Pipeline assemble_passes(const K& kernel, const SolverOptions& o, PairTable& table, bool drifts_after_kick) {
  Pipeline pipeline;
  auto& passes = pipeline.passes;
  const bool continuity = o.density == DensityForm::continuity;
  const bool newtonian = o.mu > 0.0;
  const Domain& d = o.domain;
  const Periodicity periodicity{d.periodic_x ? d.x_max - d.x_min : 0.0, d.periodic_y ? d.y_max - d.y_min : 0.0};
  with_flag(d.periodic_x || d.periodic_y, [&](auto periodic) {
    with_flag(!continuity, [&](auto with_w) {
      passes.push_back(std::make_unique<PairTablePass<K, periodic.value, with_w.value>>(kernel, periodicity, table));
      return 0;
    });
    return 0;
  });
  if (!continuity) passes.push_back(std::make_unique<SummationDensityPass<K>>(kernel, table, o.eos.rho0));
  with_flag(continuity, [&](auto c) {
    with_flag(newtonian, [&](auto v) {
      if constexpr (c.value || v.value) passes.push_back(std::make_unique<RatesPass<c.value, v.value>>(table));
      return 0;
    });
    return 0;
  });
  pipeline.first_force = passes.size();
  passes.push_back(std::make_unique<PressurePass>(o.eos));
  const MomentumParameters momentum{o.gravity_x, o.gravity_y, o.mu, o.artificial_viscosity, o.eos.c0};
  with_flag(newtonian, [&](auto v) {
    with_flag(o.artificial_viscosity > 0.0, [&](auto av) {
      passes.push_back(std::make_unique<MomentumPass<v.value, av.value>>(table, momentum));
      return 0;
    });
    return 0;
  });
  if (continuity && drifts_after_kick) pipeline.density_rate_after_kick = std::make_unique<RatesPass<true, false>>(table);
  return pipeline;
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

}  // namespace

DensityForm parse_density_form(std::string_view name) {
  if (name == "continuity") return DensityForm::continuity;
  if (name == "summation") return DensityForm::summation;
  throw std::invalid_argument("unknown density form '" + std::string(name) + "' (choose continuity or summation)");
}

std::string_view to_string(DensityForm form) { return form == DensityForm::continuity ? "continuity" : "summation"; }

Solver::Solver(ParticleStore& store, SolverOptions options)
    : store_(store),
      options_(std::move(options)),
      support_(kernel_support(options_.kernel)),
      search_(make_search(options_)),
      integrator_(make_integrator(options_.integrator,
                                  {options_.density == DensityForm::continuity, options_.eos.rho0})) {
  integrator_->enable_fields(store_);
  store_.enable(OptionalField::acceleration);
  store_.enable(OptionalField::density_rate);
  if (options_.mu > 0.0) store_.enable(OptionalField::strain_rate);
  pipeline_ = std::visit(
      [&](const auto& k) { return assemble_passes(k, options_, pair_table_, integrator_->drifts_density_after_kick()); },
      options_.kernel);
  options_.time_step.mu = options_.mu;
  options_.time_step.artificial_viscosity = options_.artificial_viscosity;
  evaluate();
}

Solver::~Solver() = default;

std::vector<std::string> Solver::pass_names() const {
  std::vector<std::string> names;
  for (const auto& pass : pipeline_.passes) names.emplace_back(pass->name());
  if (pipeline_.density_rate_after_kick) names.emplace_back("continuity_after_kick");
  return names;
}

void Solver::build_neighbours() {
  try {
    search_->build(SearchInput{store_.x, store_.y, store_.h, support_}, neighbours_);
  } catch (const std::invalid_argument& e) {
    throw SimulationError("at t = " + std::to_string(time_) + " s (step " + std::to_string(steps_) + "): " + e.what());
  }
}

void Solver::evaluate() {
  check_state();
  build_neighbours();
  for (auto& pass : pipeline_.passes) pass->run(store_, neighbours_);
}

StepReport Solver::step(double max_dt) {
  const TimeStepChoice choice = choose_time_step(store_, options_.time_step, options_.eos);
  StepReport report{choice.dt, choice.limit};
  if (max_dt < report.dt) report = {max_dt, TimeStepLimit::output};
  if (!(report.dt > 0.0) || !std::isfinite(report.dt)) {
    std::ostringstream os;
    os << "time step became " << report.dt << " (limit: " << to_string(choice.limit) << ") at t = " << time_;
    throw SimulationError(os.str());
  }

  const double t_eval = time_ + integrator_->evaluation_point() * report.dt;
  integrator_->predict(store_, report.dt);
  move_walls(time_, t_eval);
  wrap_periodic();
  // Re-sort the store into cell order, so that neighbours are near in memory and the pair loops
  // walk it forwards. The cell order, not a backend's own search order, keeps runs with
  // different backends bitwise identical.
  if (options_.sort_interval > 0 && steps_ % static_cast<std::size_t>(options_.sort_interval) == 0) {
    const double h_max = *std::max_element(store_.h.begin(), store_.h.end());
    sort_by_cell(store_, support_ * h_max, sort_grid_);
  }
  build_neighbours();
  const auto& passes = pipeline_.passes;
  for (std::size_t k = 0; k < pipeline_.first_force; ++k) passes[k]->run(store_, neighbours_);
  integrator_->before_forces(store_, report.dt);
  for (std::size_t k = pipeline_.first_force; k < passes.size(); ++k) passes[k]->run(store_, neighbours_);
  integrator_->correct(store_, report.dt);
  move_walls(t_eval, time_ + report.dt);
  if (pipeline_.density_rate_after_kick) {  // the same pair table, the new velocities
    pipeline_.density_rate_after_kick->run(store_, neighbours_);
    integrator_->after_kick(store_, report.dt);
  }
  wrap_periodic();
  time_ += report.dt;
  ++steps_;
  if (remove_leaving_fluid()) build_neighbours();  // keep neighbours() matching the store
  check_state();
  return report;
}

void Solver::move_walls(double t0, double t1) {
  ParticleStore& s = store_;
  for (const WallMotion& motion : options_.wall_motions) {
    const auto [ux, uy] = motion.velocity(0.5 * (t0 + t1));
    const auto [vx, vy] = motion.velocity(t1);
    const double dt = t1 - t0;
    parallel_for_particles(s.size(), [&](std::size_t i) {
      if (s.id[i] < motion.first_id || s.id[i] >= motion.end_id) return;
      s.x[i] += dt * ux;
      s.y[i] += dt * uy;
      s.vx[i] = vx;
      s.vy[i] = vy;
    });
  }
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

bool Solver::remove_leaving_fluid() {
  const bool remove_escaped = options_.escaped == EscapePolicy::remove;
  if (options_.outlets.empty() && !remove_escaped) return false;
  ParticleStore& s = store_;
  const std::size_t n = s.size();
  remove_flag_.assign(n, 0);
  std::size_t at_outlets = 0, escaped = 0;
  double mass = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    const bool in_outlet = std::any_of(options_.outlets.begin(), options_.outlets.end(), [&](const Rectangle& r) {
      return s.x[i] > r.x0 && s.x[i] < r.x1 && s.y[i] > r.y0 && s.y[i] < r.y1;
    });
    const bool outside = remove_escaped && !options_.domain.contains(s.x[i], s.y[i]);
    if (!in_outlet && !outside) continue;
    remove_flag_[i] = 1;
    mass += s.m[i];
    ++(in_outlet ? at_outlets : escaped);
  }
  if (at_outlets + escaped == 0) return false;
  s.remove_if_flagged(remove_flag_);
  removed_at_outlets_ += at_outlets;
  removed_escaped_ += escaped;
  removed_mass_ += mass;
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
      os << " left the domain [" << d.x_min << ", " << d.x_max << "] x [" << d.y_min << ", " << d.y_max
         << "]: fluid escaped through a wall";
      throw SimulationError(os.str());
    }
  }
}

}  // namespace sph
