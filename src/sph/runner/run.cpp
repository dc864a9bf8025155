#include "sph/runner/run.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>

#include "sph/diagnostics/flow_diagnostics.hpp"
#include "sph/diagnostics/stability_criteria.hpp"
#include "sph/io/csv_writer.hpp"
#include "sph/io/file_output.hpp"
#include "sph/io/json_output.hpp"
#include "sph/io/vtk_series_writer.hpp"
#include "sph/runner/analysis_probe.hpp"
#include "sph/runner/diagnostics_plot.hpp"
#include "sph/runner/output_folder.hpp"
#include "sph/runner/picture_series.hpp"
#include "sph/runner/probe_series.hpp"
#include "sph/runner/report.hpp"
#include "sph/runner/thread_governor.hpp"
#include "sph/scene/size_estimate.hpp"

namespace sph {

namespace {

using Clock = std::chrono::steady_clock;

// The time-ordered list of moments something is written: every output interval, every picture.
class OutputSchedule {
 public:
  OutputSchedule(const Scene& scene) : interval_(scene.output.interval), end_(scene.end_time) {
    pictures_ = scene.output.picture_times;
    std::sort(pictures_.begin(), pictures_.end());
  }
  // The next moment after t (or end_time).
  double next(double t) const {
    double target = std::min(end_, (std::floor(t / interval_ + tolerance) + 1.0) * interval_);
    for (double p : pictures_)
      if (p > t + tolerance * interval_) {
        target = std::min(target, p);
        break;
      }
    return target;
  }
  bool is_output(double t) const { return near_multiple(t) || reached_end(t); }
  bool reached_end(double t) const { return t >= end_ - tolerance * interval_; }
  // More pictures, none before the ones drawn so far (an analysis asks for them once it knows when).
  void add_pictures(const std::vector<double>& times) {
    pictures_.insert(pictures_.end(), times.begin(), times.end());
    std::sort(pictures_.begin() + static_cast<std::ptrdiff_t>(next_picture_), pictures_.end());
  }
  // Picture times reached by t and not drawn yet.
  std::vector<double> pictures_due(double t) {
    std::vector<double> due;
    while (next_picture_ < pictures_.size() && pictures_[next_picture_] <= t + tolerance * interval_)
      due.push_back(pictures_[next_picture_++]);
    return due;
  }
  void persist(io::Archive& a) {
    a.section("schedule");
    a(pictures_, next_picture_);
  }

 private:
  static constexpr double tolerance = 1e-9;
  bool near_multiple(double t) const {
    const double k = std::round(t / interval_);
    return std::abs(t - k * interval_) <= tolerance * interval_;
  }
  double interval_, end_;
  std::vector<double> pictures_;
  std::size_t next_picture_ = 0;
};

// The diagnostics.csv row, as named columns.
struct Row {
  double t;
  std::size_t steps;
  double dt;
  TimeStepLimit limit;
  FlowDiagnostics flow;
  std::size_t removed;
  double drained_mass, escaped_mass;
  std::vector<double> probe;  // the analysis' own columns
  void persist(io::Archive& a) { a(t, steps, dt, limit, flow, removed, drained_mass, escaped_mass, probe); }
};

// What the run has recorded and counted so far: the summary is made of it, a checkpoint holds it.
struct RunRecord {
  std::vector<Row> rows;
  std::map<TimeStepLimit, std::size_t> limit_counts;
  TimeStepLimit last_limit = TimeStepLimit::fixed;
  double last_dt = 0.0;
  double particle_steps = 0.0;  // summed per step: splitting, merging and outlets change the count
  std::optional<StabilityVerdict> verdict;  // the first limit the run broke
  std::vector<std::string> warnings;
  std::vector<double> resumed_at;  // the times it was resumed from

  void persist(io::Archive& a) {
    a.section("record");
    a(rows, limit_counts, last_limit, last_dt, particle_steps, warnings, resumed_at);
    bool broke = verdict.has_value();
    a(broke);
    if (!broke) return verdict.reset();
    if (!verdict) verdict.emplace();
    a(verdict->measure, verdict->value, verdict->limit, verdict->t, verdict->where);
  }
};

std::vector<std::string> csv_columns(const AnalysisProbe* probe) {
  std::vector<std::string> c = {"t", "steps", "dt", "dt_limit", "fluid_particles", "removed_particles"};
  if (probe)
    for (const std::string& name : probe->columns()) c.push_back(name);
  c.insert(c.end(), {"mass", "drained_mass", "mass_balance_error", "kinetic_energy", "potential_energy",
                     "max_density_error", "min_pair_distance_over_dp", "wall_penetrations", "mean_density_error", "clumped_fraction", "void_fraction", "voids",
                     "kernel_sum_spread", "density_noise", "max_speed"});
  return c;
}

// Mass in the fluid + drained + escaped - the initial fluid mass: zero to round-off.
double mass_balance_error(const Row& r, const Row& first) {
  return r.flow.mass + r.drained_mass + r.escaped_mass - first.flow.mass;
}

std::vector<double> csv_values(const Row& r, const Row& first) {
  std::vector<double> v = {r.t, static_cast<double>(r.steps), r.dt, static_cast<double>(r.limit),
                           static_cast<double>(r.flow.fluid_particles), static_cast<double>(r.removed)};
  v.insert(v.end(), r.probe.begin(), r.probe.end());
  const FlowDiagnostics& f = r.flow;
  v.insert(v.end(), {f.mass, r.drained_mass, mass_balance_error(r, first), f.kinetic_energy, f.potential_energy,
                     f.max_density_error, f.min_pair_distance_over_dp, static_cast<double>(f.wall_penetrations), f.mean_density_error, f.clumped_fraction, f.void_fraction,
                     static_cast<double>(f.voids), f.kernel_sum_spread, f.density_noise, f.max_speed});
  return v;
}

// The rates are over `wall_seconds` since the solver was at `start` (the run's start, or where it resumed).
void print_progress(const Solver& solver, const Scene& scene, std::size_t particles, TimeStepLimit limit, double dt,
                    double wall_seconds, const Row& start, bool to_terminal) {
  const double rate = wall_seconds > 0.0 ? static_cast<double>(solver.steps() - start.steps) / wall_seconds : 0.0;
  const double sim_rate = wall_seconds > 0.0 ? (solver.time() - start.t) / wall_seconds : 0.0;
  const double eta = sim_rate > 0.0 ? (scene.end_time - solver.time()) / sim_rate : 0.0;
  std::fprintf(stderr, "%st = %.4f / %.4g s  step %zu  dt %.2e (%s)  %zu particles  %.0f steps/s  ETA %dm%02ds%s",
               to_terminal ? "\r" : "", solver.time(), scene.end_time, solver.steps(), dt,
               std::string(to_string(limit)).c_str(), particles, rate, static_cast<int>(eta) / 60,
               static_cast<int>(eta) % 60, to_terminal ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace

Resumable read_checkpoint(const std::filesystem::path& run_dir) {
  if (!std::filesystem::exists(run_dir / checkpoint_file) && std::filesystem::exists(run_dir / "summary.json") &&
      read_summary(run_dir)["status"].asString() == "done")
    throw io::ArchiveError("the run in '" + run_dir.string() + "' reached its end (summary.json: done): nothing to resume");
  Resumable r;
  r.checkpoint = io::Checkpoint::read(run_dir / checkpoint_file);
  r.persist(r.checkpoint.part("scene"));
  return r;
}

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  RunResult result;
  io::Checkpoint* const resumed = options.resume;
  refuse_if_too_big(estimate_run(scene), available_memory_bytes(),
                    options.write_files ? std::min(options.disk_budget, available_disk_bytes(options.out_dir))
                                        : std::numeric_limits<double>::infinity());
  BuiltScene built = build_scene(scene);
  ParticleStore& store = built.particles;
  const std::size_t fluid_count = store.count(ParticleKind::fluid), wall_count = store.count(ParticleKind::wall);
  if (resumed) store.persist(resumed->part("particles"));
  const std::unique_ptr<Solver> solver_owner = resumed ? std::make_unique<Solver>(store, built.solver, resumed->part("solver"))
                                                       : std::make_unique<Solver>(store, built.solver);
  Solver& solver = *solver_owner;
  const std::unique_ptr<AnalysisProbe> probe = make_analysis_probe(scene);
  if (probe && resumed) probe->persist(resumed->part("analysis"));

  FlowMeasureOptions measures;
  measures.rho0 = scene.solver.eos.rho0;
  measures.gravity_x = scene.solver.gravity_x;
  measures.gravity_y = scene.solver.gravity_y;
  measures.kernel = scene.solver.kernel;
  const Domain& domain = scene.solver.domain;
  if (domain.periodic_x) measures.periodicity.lx = domain.x_max - domain.x_min, measures.x_origin = domain.x_min;
  if (domain.periodic_y) measures.periodicity.ly = domain.y_max - domain.y_min, measures.y_origin = domain.y_min;
  for (const Wall& w : scene.walls) {
    if (const auto* tank = std::get_if<TankWalls>(&w.shape)) measures.tanks.push_back({tank->interior, tank->closed_top});
    if (const auto solid = wall_penetration_region(w, scene.dp)) measures.solids.push_back(*solid);
  }
  const StabilityCriteria& criteria = scene.stability;
  measures.clump_distance = criteria.clump_distance;
  measures.void_gap = criteria.void_gap;
  // Energy is not conserved by design where walls move, fluid drains or gravity drives along a
  // periodic axis.
  const bool energy_judged = built.solver.wall_motions.empty() && built.solver.outlets.empty() &&
                             !(domain.periodic_x && scene.solver.gravity_x != 0.0) &&
                             !(domain.periodic_y && scene.solver.gravity_y != 0.0);

  PictureSeries pictures(scene, store, options.write_files ? &options.out_dir : nullptr);  // checks its fields
  // A summary that says only how the run stands, until the full one replaces it at the end.
  auto write_status = [&](const char* status, const std::string& diagnosis) {
    Json::Value summary;
    summary["scene"] = scene.name;
    summary["status"] = status;
    summary["output_failed"] = std::string(status) == "output failed";
    summary["diagnosis"] = diagnosis;
    io::write_json(options.out_dir / "summary.json", summary);
  };
  std::optional<OutputFolder> folder;  // locked, cleaned and watched while the run writes into it
  if (options.write_files) {
    folder.emplace(options.out_dir, resumed ? EarlierOutput::resume : options.overwrite ? EarlierOutput::overwrite : EarlierOutput::refuse);
    // After a SIGKILL it says why there is no summary.
    write_status("running", "no summary: the run is still going, or was killed before its end (diagnostics.csv holds what it reached)");
    io::write_file_atomic(options.out_dir / "scene_as_run.yaml", scene.effective_yaml);
  }
  std::unique_ptr<io::VtkSeriesWriter> vtk;
  std::unique_ptr<io::CsvWriter> csv;
  std::unique_ptr<ProbeSeries> probe_series;
  try {
    if (options.write_files) {
      if (scene.output.vtk) vtk = std::make_unique<io::VtkSeriesWriter>(options.out_dir);
      if (vtk && resumed) vtk->persist(resumed->part("vtk"));
      const std::filesystem::path path = options.out_dir / "diagnostics.csv";
      if (resumed) {
        std::uint64_t size = 0;
        io::Archive& part = resumed->part("diagnostics");
        part.section("diagnostics.csv");
        part(size);
        csv = std::make_unique<io::CsvWriter>(path, csv_columns(probe.get()), size);
      } else {
        csv = std::make_unique<io::CsvWriter>(path, csv_columns(probe.get()));
      }
      if (resumed) pictures.resume(resumed->part("pictures"));
    }
    probe_series = std::make_unique<ProbeSeries>(scene, options.write_files ? &options.out_dir : nullptr,
                                                 resumed ? &resumed->part("probes") : nullptr);
  } catch (const std::exception& e) {  // nothing ran: the summary says why, and the caller is told
    write_status("output failed", std::string("output failed before the first step: ") + e.what());
    throw;
  }

  RunRecord record_so_far;
  record_so_far.last_limit = scene.solver.time_step.adaptive ? TimeStepLimit::acoustic : TimeStepLimit::fixed;
  OutputSchedule schedule(scene);
  double earlier_wall_seconds = 0.0;  // before the run was last resumed
  double output_seconds = 0.0;        // writing rows, frames, pictures and checkpoints
  if (resumed) {
    record_so_far.persist(resumed->part("run"));
    resumed->part("timing").section("timing");
    resumed->part("timing")(earlier_wall_seconds, solver.profile().seconds, output_seconds);
    schedule.persist(resumed->part("schedule"));
    record_so_far.resumed_at.push_back(solver.time());
    result.stable = !record_so_far.verdict;
  }
  std::vector<Row>& rows = record_so_far.rows;
  std::map<TimeStepLimit, std::size_t>& limit_counts = record_so_far.limit_counts;
  TimeStepLimit& last_limit = record_so_far.last_limit;
  double& last_dt = record_so_far.last_dt;
  double& particle_steps = record_so_far.particle_steps;
  std::optional<StabilityVerdict>& verdict = record_so_far.verdict;
  std::vector<std::string>& warnings = record_so_far.warnings;
  auto energy = [](const Row& r) { return r.flow.kinetic_energy + r.flow.potential_energy; };
  auto record = [&]() {
    Row row{solver.time(), solver.steps(), last_dt, last_limit, measure_flow(store, solver.neighbours(), measures),
            solver.removed_at_outlets() + solver.removed_escaped(), solver.drained_mass(), solver.escaped_mass(),
            probe ? probe->measure(store, solver.time()) : std::vector<double>{}};
    rows.push_back(row);  // first: the summary below always has a row to read
    if (folder) folder->check_intact();
    if (csv) csv->write_row(csv_values(row, rows.front()));
    probe_series->record(store, solver.time());
    if (vtk) vtk->write(store, solver.time());
    pictures.movie_frame(store, solver.time());
    const double e0 = energy(rows.front());
    std::optional<double> gain;
    if (energy_judged && e0 != 0.0) gain = (energy(row) - e0) / std::abs(e0);
    if (!verdict && (verdict = judge_stability(criteria, row.flow, gain, row.t))) {
      result.stable = false;
      if (options.progress) std::fprintf(stderr, "%ssph: unstable: %s\n", isatty(STDERR_FILENO) ? "\n" : "", verdict->describe().c_str());
    }
    if (warnings.empty() && row.flow.mean_density_error > criteria.warn_mean_density_error) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "weak compressibility violated: mean density error %.3g > %.3g at t = %.4g s (c0 too small?)",
                    row.flow.mean_density_error, criteria.warn_mean_density_error, row.t);
      warnings.emplace_back(text);
      if (options.progress) std::fprintf(stderr, "%ssph: warning: %s\n", isatty(STDERR_FILENO) ? "\n" : "", text);
    }
  };
  auto draw_pictures = [&]() {
    const Clock::time_point began = Clock::now();
    for (double t : schedule.pictures_due(solver.time())) pictures.picture(store, t);
    output_seconds += std::chrono::duration<double>(Clock::now() - began).count();
  };

  const bool terminal = options.progress && isatty(STDERR_FILENO);
  const int allowed_threads = omp_get_max_threads();
  ThreadGovernor governor(allowed_threads, options.adapt_threads);
  const Clock::time_point start = Clock::now();
  Row session_start{};
  session_start.t = solver.time();
  session_start.steps = solver.steps();
  Clock::time_point last_progress = start;
  // An output time's row, and what the analysis makes of it: more pictures, or a reason to stop.
  auto record_output = [&]() -> std::optional<std::string> {
    const Clock::time_point began = Clock::now();
    record();
    output_seconds += std::chrono::duration<double>(Clock::now() - began).count();
    if (!probe) return std::nullopt;
    std::optional<std::string> done = probe->finished(rows.back().t, rows.back().probe);
    schedule.add_pictures(probe->picture_times());
    return done;
  };
  // The whole state, for sph resume: written whole or not at all (a temporary file renamed).
  const double checkpoint_every = options.checkpoint_every;
  std::size_t checkpoints_written = 0;
  double checkpoint_seconds = 0.0;
  auto write_checkpoint = [&]() {
    if (!options.write_files) return;
    const Clock::time_point began = Clock::now();
    io::Checkpoint c;
    Resumable what{{}, scene.effective_yaml, scene.source, checkpoint_every, solver.time()};
    what.persist(c.part("scene"));
    store.persist(c.part("particles"));
    solver.persist(c.part("solver"));
    if (probe) probe->persist(c.part("analysis"));
    record_so_far.persist(c.part("run"));
    double wall_seconds = earlier_wall_seconds + std::chrono::duration<double>(Clock::now() - start).count();
    c.part("timing").section("timing");
    c.part("timing")(wall_seconds, solver.profile().seconds, output_seconds);
    schedule.persist(c.part("schedule"));
    if (vtk) vtk->persist(c.part("vtk"));
    std::uint64_t csv_size = csv->size();
    c.part("diagnostics").section("diagnostics.csv");
    c.part("diagnostics")(csv_size);
    pictures.save(c.part("pictures"));
    probe_series->save(c.part("probes"));
    c.write(options.out_dir / checkpoint_file);
    ++checkpoints_written;
    checkpoint_seconds += std::chrono::duration<double>(Clock::now() - began).count();
    output_seconds += std::chrono::duration<double>(Clock::now() - began).count();
  };
  // The first checkpoint time after t.
  auto next_checkpoint = [&](double t) {
    return checkpoint_every > 0.0 ? (std::floor(t / checkpoint_every + 1e-9) + 1.0) * checkpoint_every
                                  : std::numeric_limits<double>::infinity();
  };
  double checkpoint_due = next_checkpoint(solver.time());
  std::optional<std::string> analysis_done;
  auto stopped_unstable = [&] { return verdict && criteria.stop_when_unstable; };
  try {
    if (!resumed) {
      analysis_done = record_output();
      draw_pictures();
      if (stopped_unstable()) result.diagnosis = "unstable at the start: " + verdict->describe();
      if (analysis_done) result.ended_by = *analysis_done;
    }
    while (!stopped_unstable() && !analysis_done && !schedule.reached_end(solver.time())) {
      if (options.stop_requested && options.stop_requested->load()) {
        write_checkpoint();
        result.interrupted = true;
        result.diagnosis = "interrupted at t = " + std::to_string(solver.time()) + " s";
        break;
      }
      const Clock::time_point step_start = Clock::now();
      const StepReport step = solver.step(schedule.next(solver.time()) - solver.time());
      governor.after_step(std::chrono::duration<double>(Clock::now() - step_start).count(), store.size());
      particle_steps += static_cast<double>(store.size());
      last_dt = step.dt;
      last_limit = step.limit;
      ++limit_counts[step.limit];
      if (schedule.is_output(solver.time())) analysis_done = record_output();
      draw_pictures();
      if (analysis_done) {
        result.ended_by = *analysis_done;
        break;
      }
      if (stopped_unstable()) {
        result.diagnosis = "unstable: " + verdict->describe();
        break;
      }
      if (schedule.reached_end(solver.time())) break;  // done: no checkpoint to resume from
      if (solver.time() >= options.stop_at) {
        write_checkpoint();
        result.interrupted = result.paused = true;
        result.diagnosis = "paused at t = " + std::to_string(solver.time()) + " s (--stop-at)";
        break;
      }
      if (solver.time() >= checkpoint_due - 1e-9 * checkpoint_every) {
        write_checkpoint();
        checkpoint_due = next_checkpoint(solver.time());
      }
      const Clock::time_point now = Clock::now();
      if (options.progress && now - last_progress > std::chrono::milliseconds(terminal ? 500 : 10000)) {
        print_progress(solver, scene, store.size(), step.limit, step.dt, std::chrono::duration<double>(now - start).count(),
                       session_start, terminal);
        last_progress = now;
      }
    }
  } catch (const SimulationError& e) {
    result.stable = false;
    result.diagnosis = e.what();
    try {
      record();  // the state that failed the check, for a look in ParaView
    } catch (const std::exception& output) {
      result.diagnosis += std::string("; its output failed too: ") + output.what();
    }
  } catch (const std::runtime_error& e) {  // the writers' errors: the disk full, the folder gone
    result.output_failed = true;
    result.diagnosis = std::string("output failed: ") + e.what();
  } catch (const std::bad_alloc&) {  // what was written stays, and the summary says why it ends here
    result.diagnosis = "out of memory at t = " + std::to_string(solver.time()) + " s (" + std::to_string(store.size()) + " particles)";
  } catch (const std::exception& e) {  // a bug: stop with what was written, and say so
    result.diagnosis = std::string("internal error (please report it): ") + e.what();
  }
  const double wall_seconds = earlier_wall_seconds + std::chrono::duration<double>(Clock::now() - start).count();
  omp_set_num_threads(allowed_threads);  // the caller's setting, whatever the governor chose last
  if (options.progress) {
    print_progress(solver, scene, store.size(), last_limit, last_dt, wall_seconds - earlier_wall_seconds, session_start, terminal);
    if (terminal) std::fprintf(stderr, "\n");
  }

  Json::Value& s = result.summary;
  s["scene"] = scene.name;
  s["source"] = scene.source;
  s["fluid_particles"] = static_cast<Json::UInt64>(fluid_count);
  s["wall_particles"] = static_cast<Json::UInt64>(wall_count);
  s["steps"] = static_cast<Json::UInt64>(solver.steps());
  s["sim_time"] = solver.time();
  s["end_time"] = scene.end_time;
  s["wall_seconds"] = wall_seconds;
  s["threads"] = allowed_threads;
  if (governor.steps_on_one() > 0 && allowed_threads > 1) {  // the governor ran some steps on one thread
    s["steps_on_one_thread"] = static_cast<Json::UInt64>(governor.steps_on_one());
    s["steps_on_all_threads"] = static_cast<Json::UInt64>(governor.steps_on_allowed());
  }
  s["particle_steps_per_second"] = wall_seconds > 0.0 ? particle_steps / wall_seconds : 0.0;
  s["kernel"] = std::string(kernel_name(scene.solver.kernel));
  s["h_over_dp"] = scene.h_over_dp;
  s["dp"] = scene.dp;
  s["integrator"] = std::string(solver.integrator_name());
  s["density"] = std::string(to_string(scene.solver.density));
  s["neighbour_search"] = std::string(solver.neighbour_search_name());
  s["c0"] = scene.solver.eos.c0;
  s["viscosity"] = scene.solver.mu;
  s["artificial_viscosity"] = scene.solver.artificial_viscosity;
  for (const std::string& pass : solver.pass_names()) s["passes"].append(pass);
  for (const auto& [limit, count] : limit_counts) s["dt_limits"][std::string(to_string(limit))] = static_cast<Json::UInt64>(count);
  s["stable"] = result.stable;
  s["interrupted"] = result.interrupted;
  s["ended_by"] = result.ended_by;

  // Stability measures over the whole run (the Fig. 3 comparison): each one's worst output time.
  Json::Value& st = s["stability"];
  FlowDiagnostics worst;
  worst.min_pair_distance_over_dp = std::numeric_limits<double>::infinity();
  for (const Row& r : rows) {
    const FlowDiagnostics& f = r.flow;
    worst.max_density_error = std::max(worst.max_density_error, f.max_density_error);
    worst.mean_density_error = std::max(worst.mean_density_error, f.mean_density_error);
    if (std::isfinite(f.min_pair_distance_over_dp))
      worst.min_pair_distance_over_dp = std::min(worst.min_pair_distance_over_dp, f.min_pair_distance_over_dp);
    worst.wall_penetrations = std::max(worst.wall_penetrations, f.wall_penetrations);
    worst.clumped_fraction = std::max(worst.clumped_fraction, f.clumped_fraction);
    worst.void_fraction = std::max(worst.void_fraction, f.void_fraction);
    worst.kernel_sum_spread = std::max(worst.kernel_sum_spread, f.kernel_sum_spread);
    worst.density_noise = std::max(worst.density_noise, f.density_noise);
  }
  st["max_density_error"] = worst.max_density_error;
  st["max_mean_density_error"] = worst.mean_density_error;
  st["min_pair_distance_over_dp"] = std::isfinite(worst.min_pair_distance_over_dp) ? worst.min_pair_distance_over_dp : 0.0;
  st["max_wall_penetrations"] = static_cast<Json::UInt64>(worst.wall_penetrations);
  st["max_clumped_fraction"] = worst.clumped_fraction;
  st["max_void_fraction"] = worst.void_fraction;
  st["max_kernel_sum_spread"] = worst.kernel_sum_spread;
  st["max_density_noise"] = worst.density_noise;
  const double e0 = energy(rows.front()), e1 = energy(rows.back());
  st["energy_change_over_initial_potential"] = e0 != 0.0 ? (e1 - e0) / std::abs(e0) : 0.0;
  // The least-squares slope of (E - E0) / |E0| against t [1/s].
  double st_sum = 0.0, t_sum = 0.0, tt_sum = 0.0, te_sum = 0.0;
  for (const Row& r : rows) {
    const double g = e0 != 0.0 ? (energy(r) - e0) / std::abs(e0) : 0.0;
    st_sum += g, t_sum += r.t, tt_sum += r.t * r.t, te_sum += r.t * g;
  }
  const double count = static_cast<double>(rows.size()), det = count * tt_sum - t_sum * t_sum;
  st["energy_drift_per_second"] = det > 0.0 ? (count * te_sum - t_sum * st_sum) / det : 0.0;
  st["energy_judged"] = energy_judged;
  st["on_unstable"] = criteria.stop_when_unstable ? "stop" : "continue";
  if (verdict) {
    Json::Value& v = s["instability"];
    v["measure"] = verdict->measure;
    v["value"] = verdict->value;
    v["limit"] = verdict->limit;
    v["t"] = verdict->t;
    if (verdict->where.known()) {
      v["particle_id"] = static_cast<Json::UInt64>(verdict->where.id);
      v["x"] = verdict->where.x;
      v["y"] = verdict->where.y;
    }
    v["text"] = verdict->describe();
  }
  s["warnings"] = Json::Value(Json::arrayValue);
  for (const std::string& w : warnings) s["warnings"].append(w);
  for (const double t : record_so_far.resumed_at) s["resumed_at"].append(t);
  // Where the time went: each part of the steps, the output, and what is left (the loop, the
  // progress line, the start).
  if (wall_seconds > 0.0) {
    Json::Value& shares = s["time_shares"];
    double accounted = output_seconds;
    for (std::size_t part = 0; part < StepProfile::count; ++part) {
      const double seconds = solver.profile().seconds[part];
      accounted += seconds;
      if (seconds > 0.0) shares[std::string(StepProfile::names[part])] = seconds / wall_seconds;
    }
    shares["output"] = output_seconds / wall_seconds;
    shares["other"] = std::max(0.0, 1.0 - accounted / wall_seconds);
  }
  if (checkpoints_written > 0) {
    s["checkpoints"]["written"] = static_cast<Json::UInt64>(checkpoints_written);
    s["checkpoints"]["seconds"] = checkpoint_seconds;  // writing them, this session
  }
  st["mass_balance_error"] = mass_balance_error(rows.back(), rows.front());
  s["drained_mass"] = solver.drained_mass();
  s["escaped_mass"] = solver.escaped_mass();
  if (scene.solver.refinement) {
    s["refinement"]["split_particles"] = static_cast<Json::UInt64>(solver.split_count());
    s["refinement"]["merged_groups"] = static_cast<Json::UInt64>(solver.merge_count());
    s["refinement"]["fluid_particles_at_end"] = static_cast<Json::UInt64>(store.count(ParticleKind::fluid));
  }
  s["removed_at_outlets"] = static_cast<Json::UInt64>(solver.removed_at_outlets());
  s["removed_escaped"] = static_cast<Json::UInt64>(solver.removed_escaped());

  // The analysis and the files drawn at the end (none after an output failed: the folder is gone or
  // the disk full); a failure is stated in the summary, written last.
  const bool write_files = options.write_files && !result.output_failed;
  try {
    if (write_files) folder->check_intact();
    if (probe && rows.size() > 1) {
      std::vector<double> times;
      std::vector<std::vector<double>> values;
      for (const Row& r : rows) {
        times.push_back(r.t);
        values.push_back(r.probe);
      }
      s["validation"] = probe->summarise(times, values, write_files ? &options.out_dir : nullptr);
      if (write_files && !probe->draws_own_plots() && write_analysis_plot(options.out_dir, probe->columns()))
        s["analysis_plot"] = "analysis.png";
    }
    if (!scene.probes.empty()) s["probes"] = probe_series->finish(write_files);
    pictures.finish(s, write_files);
    if (write_files) s["diagnostics_plot"] = write_diagnostics_plot(options.out_dir, criteria) ? "diagnostics.png" : "";
  } catch (const std::exception& e) {
    result.output_failed = true;
    result.diagnosis += (result.diagnosis.empty() ? "" : "; ") + std::string("output failed: ") + e.what();
  }
  s["diagnosis"] = result.diagnosis;
  s["output_failed"] = result.output_failed;
  s["status"] = result.paused ? "paused" : result.interrupted ? "interrupted" : result.output_failed ? "output failed" : !result.diagnosis.empty() ? "stopped" : "done";
  if (options.write_files) io::write_json(options.out_dir / "summary.json", s);  // recreates a removed folder to say so
  // A run that reached its end has nothing to resume; any other keeps its checkpoint.
  if (options.write_files && s["status"].asString() == "done") {
    std::error_code ignored;
    std::filesystem::remove(options.out_dir / checkpoint_file, ignored);
  }
  return result;
}

}  // namespace sph
