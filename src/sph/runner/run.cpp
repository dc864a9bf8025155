#include "sph/runner/run.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>

#include "sph/diagnostics/flow_diagnostics.hpp"
#include "sph/io/file_output.hpp"
#include "sph/io/json_output.hpp"
#include "sph/runner/analysis_probe.hpp"
#include "sph/runner/output_folder.hpp"
#include "sph/runner/report.hpp"
#include "sph/runner/run_outputs.hpp"
#include "sph/runner/run_record.hpp"
#include "sph/runner/thread_governor.hpp"
#include "sph/scene/size_estimate.hpp"
#include "sph/solver/distribution.hpp"

namespace sph {

namespace {

using Clock = std::chrono::steady_clock;

// The time-ordered list of moments something is written: every output interval, every probe
// interval, every picture.
class OutputSchedule {
 public:
  OutputSchedule(const Scene& scene)
      : interval_(scene.output.interval), probe_interval_(scene.output.probe_interval), end_(scene.end_time) {
    pictures_ = scene.output.picture_times;
    std::sort(pictures_.begin(), pictures_.end());
  }
  // The next moment after t (or end_time).
  double next(double t) const {
    double target = std::min(end_, next_multiple(t, interval_));
    if (probe_interval_ > 0.0) target = std::min(target, next_multiple(t, probe_interval_));
    for (double p : pictures_)
      if (p > t + tolerance * interval_) {
        target = std::min(target, p);
        break;
      }
    return target;
  }
  bool is_output(double t) const { return near_multiple(t, interval_) || reached_end(t); }
  bool is_probe_time(double t) const { return probe_interval_ > 0.0 && near_multiple(t, probe_interval_); }
  bool reached_end(double t) const { return t >= end_ - tolerance * interval_; }
  // More pictures, none before the ones drawn so far (an analysis asks for them once it knows
  // when); one whose file a picture time has already named, or past any picture time, is not drawn.
  void add_pictures(const std::vector<double>& times) {
    for (const double t : times)
      if (t < max_picture_time &&
          std::none_of(pictures_.begin(), pictures_.end(), [&](double p) { return picture_time_tag(p) == picture_time_tag(t); }))
        pictures_.push_back(t);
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
    const auto picture_time = [](double t) { return t >= 0.0 && t < max_picture_time; };
    if (a.loading() && (next_picture_ > pictures_.size() || !std::all_of(pictures_.begin(), pictures_.end(), picture_time)))
      a.refuse(std::to_string(pictures_.size()) + " picture times, " + std::to_string(next_picture_) + " drawn, not all in [0, 1e9) s");
  }

 private:
  static constexpr double tolerance = 1e-9;
  static double next_multiple(double t, double interval) { return (std::floor(t / interval + tolerance) + 1.0) * interval; }
  static bool near_multiple(double t, double interval) {
    const double k = std::round(t / interval);
    return std::abs(t - k * interval) <= tolerance * interval;
  }
  double interval_, probe_interval_, end_;
  std::vector<double> pictures_;
  std::size_t next_picture_ = 0;
};

// The process's CPU time, every thread's, user and system [s].
double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// The wall and CPU time a run has taken over its sessions (a resumed run continues them), and the
// share spent writing output (rows, frames, pictures, checkpoints).
struct RunClock {
  Clock::time_point session_start = Clock::now();
  double session_cpu_start = process_cpu_seconds();
  double earlier_seconds = 0.0, earlier_cpu_seconds = 0.0;  // before this session
  double output_seconds = 0.0;
  double seconds() const { return earlier_seconds + std::chrono::duration<double>(Clock::now() - session_start).count(); }
  double cpu_seconds() const { return earlier_cpu_seconds + process_cpu_seconds() - session_cpu_start; }
  // The solver's time per part of the step goes with it.
  void persist(io::Archive& a, StepProfile& profile) {
    a.section("timing");
    double total = a.loading() ? 0.0 : seconds(), cpu = a.loading() ? 0.0 : cpu_seconds();
    a(total, cpu, profile.seconds, output_seconds);
    if (!a.loading()) return;
    const auto valid = [](double t) { return t >= 0.0 && std::isfinite(t); };
    if (!(valid(total) && valid(cpu) && valid(output_seconds)))
      a.refuse("a wall time of " + std::to_string(total) + " s, a CPU time of " + std::to_string(cpu) + " s");
    earlier_seconds = total;
    earlier_cpu_seconds = cpu;
  }
  // Adds the time `work` takes to the output's.
  template <class Work>
  void output(Work&& work) {
    const Clock::time_point began = Clock::now();
    work();
    output_seconds += std::chrono::duration<double>(Clock::now() - began).count();
  }
};

constexpr const char* particles_part = "particles";
constexpr const char* solver_part = "solver";
constexpr const char* processes_part = "processes";

// The measures' options: the fluid's density and gravity, the walls a fluid particle must not be
// behind, the periodic axes, the pairing and void criteria.
FlowMeasureOptions flow_measure_options(const Scene& scene) {
  FlowMeasureOptions m;
  m.rho0 = scene.solver.eos.rho0;
  m.gravity_x = scene.solver.gravity_x;
  m.gravity_y = scene.solver.gravity_y;
  m.kernel = scene.solver.kernel;
  const Domain& domain = scene.solver.domain;
  if (domain.periodic_x) m.periodicity.lx = domain.x_max - domain.x_min, m.x_origin = domain.x_min;
  if (domain.periodic_y) m.periodicity.ly = domain.y_max - domain.y_min, m.y_origin = domain.y_min;
  for (const Wall& w : scene.walls) {
    if (const auto* tank = std::get_if<TankWalls>(&w.shape)) m.tanks.push_back({tank->interior, tank->closed_top});
    if (const auto solid = wall_penetration_region(w, scene.dp)) m.solids.push_back(*solid);
  }
  m.clump_distance = scene.stability.clump_distance;
  m.void_gap = scene.stability.void_gap;
  return m;
}

// Energy is not conserved by design where walls move, fluid drains, the start is damped or gravity
// drives along a periodic axis.
bool energy_conserved(const Scene& scene, const SolverOptions& solver) {
  const Domain& d = scene.solver.domain;
  return solver.wall_motions.empty() && solver.outlets.empty() && !solver.start_damping &&
         !(d.periodic_x && scene.solver.gravity_x != 0.0) && !(d.periodic_y && scene.solver.gravity_y != 0.0);
}

// A restored particle's smoothing length ten times the scene's largest is none its methods reach
// (the neighbour lists would grow a hundredfold).
void restore_particles(ParticleStore& store, io::Archive& part) {
  const double largest_h = store.empty() ? 0.0 : *std::max_element(store.h.begin(), store.h.end());
  store.persist(part);
  for (const double h : store.h)
    if (h > 10.0 * largest_h) part.refuse("a smoothing length of " + std::to_string(h) + " m, over ten times this scene's largest");
}

// summary.json's account of the run itself: what ran, how far, how fast, why it ended.
void summarise_run(const Scene& scene, const Solver& solver, const ParticleStore& store, const RunRecord& record,
                   const RunClock& clock, const ThreadGovernor& governor, int threads, std::size_t fluid, std::size_t walls,
                   const RunResult& result, Json::Value& s) {
  const double wall_seconds = clock.seconds();
  s["scene"] = scene.name;
  s["source"] = scene.source;
  s["fluid_particles"] = static_cast<Json::UInt64>(fluid);
  s["wall_particles"] = static_cast<Json::UInt64>(walls);
  s["steps"] = static_cast<Json::UInt64>(solver.steps());
  if (scene.solver.time_bins) {  // the coarse steps' sub-steps, and each bin's particles at the last step
    s["time_bins"]["sub_steps"] = static_cast<Json::UInt64>(solver.sub_steps());
    s["time_bins"]["particle_evaluations"] = static_cast<Json::UInt64>(solver.particle_evaluations());
    s["time_bins"]["last_step"] = Json::arrayValue;
    for (const std::size_t count : bin_counts(store)) s["time_bins"]["last_step"].append(static_cast<Json::UInt64>(count));
  }
  s["sim_time"] = solver.time();
  s["end_time"] = scene.end_time;
  s["wall_seconds"] = wall_seconds;
  s["cpu_seconds"] = clock.cpu_seconds();
  s["threads"] = threads;
  if (governor.steps_on_one() > 0 && threads > 1) {  // the governor ran some steps on one thread
    s["steps_on_one_thread"] = static_cast<Json::UInt64>(governor.steps_on_one());
    s["steps_on_all_threads"] = static_cast<Json::UInt64>(governor.steps_on_allowed());
    for (const ThreadGovernor::Change& c : governor.changes()) {  // this process's, as its timing
      Json::Value change;
      change["seconds"] = c.seconds;
      change["threads"] = c.threads;
      s["thread_changes"].append(change);
    }
  }
  s["particle_steps_per_second"] = wall_seconds > 0.0 ? record.particle_steps() / wall_seconds : 0.0;
  s["kernel"] = std::string(kernel_name(scene.solver.kernel));
  s["h_over_dp"] = scene.h_over_dp;
  s["dp"] = scene.dp;
  s["integrator"] = std::string(solver.integrator_name());
  s["density"] = std::string(to_string(scene.solver.density));
  s["neighbour_search"] = std::string(solver.neighbour_search_name());
  s["neighbour_skin"] = solver.neighbour_skin();
  s["neighbour_searches"] = static_cast<Json::UInt64>(solver.searches());
  s["c0"] = scene.solver.eos.c0;
  s["viscosity"] = scene.solver.mu;
  s["artificial_viscosity"] = scene.solver.artificial_viscosity;
  for (const std::string& pass : solver.pass_names()) s["passes"].append(pass);
  s["stable"] = result.stable;
  s["interrupted"] = result.interrupted;
  s["ended_by"] = result.ended_by;
  record.summarise(s);
  s["stability"]["energy_judged"] = energy_conserved(scene, solver.options());
  s["stability"]["on_unstable"] = scene.stability.stop_when_unstable ? "stop" : "continue";
  // Where the time went: each part of the steps, the output, and what is left (the loop, the
  // progress line, the start).
  if (wall_seconds > 0.0) {
    Json::Value& shares = s["time_shares"];
    double accounted = clock.output_seconds;
    for (std::size_t part = 0; part < StepProfile::count; ++part) {
      const double seconds = solver.profile().seconds[part];
      accounted += seconds;
      if (seconds > 0.0) shares[std::string(StepProfile::names[part])] = seconds / wall_seconds;
    }
    shares["output"] = clock.output_seconds / wall_seconds;
    shares["other"] = std::max(0.0, 1.0 - accounted / wall_seconds);
  }
  s["drained_mass"] = solver.drained_mass();
  s["escaped_mass"] = solver.escaped_mass();
  const OpenBoundaries& openings = solver.openings();
  for (std::size_t k = 0; k < openings.openings().size(); ++k) {  // what crossed each, both ways
    Json::Value& o = s["openings"][openings.openings()[k].name];
    const OpeningFlow& flow = openings.flows()[k];
    o["kind"] = std::string(to_string(openings.openings()[k].kind));
    o["mass_in"] = static_cast<double>(flow.mass_in);
    o["mass_out"] = static_cast<double>(flow.mass_out);
    o["particles_in"] = static_cast<Json::UInt64>(flow.particles_in);
    o["particles_out"] = static_cast<Json::UInt64>(flow.particles_out);
  }
  if (scene.solver.refinement) {
    s["refinement"]["split_particles"] = static_cast<Json::UInt64>(solver.split_count());
    s["refinement"]["merged_groups"] = static_cast<Json::UInt64>(solver.merge_count());
    s["refinement"]["fluid_particles_at_end"] = static_cast<Json::UInt64>(store.count(ParticleKind::fluid));
  }
  s["removed_at_outlets"] = static_cast<Json::UInt64>(solver.removed_at_outlets());
  s["removed_escaped"] = static_cast<Json::UInt64>(solver.removed_escaped());
}

}  // namespace

Resumable read_checkpoint(const std::filesystem::path& run_dir) {
  if (!std::filesystem::exists(std::filesystem::symlink_status(run_dir / checkpoint_file)) &&
      std::filesystem::exists(run_dir / "summary.json") && read_summary(run_dir)["status"].asString() == "done")
    throw io::ArchiveError("the run in '" + run_dir.string() + "' reached its end (summary.json: done): nothing to resume");
  Resumable r;
  // No larger than the memory at hand: it is read whole, and its state is as large again.
  r.checkpoint = io::Checkpoint::read(run_dir / checkpoint_file, static_cast<std::uint64_t>(std::min(available_memory_bytes(), 1e18)));
  r.persist(r.checkpoint.part("scene"));
  return r;
}

namespace {

// A run's parts: its particles, solver and analysis, what it records and when it writes, its
// outputs and its folder. Built fresh or restored from a checkpoint, with every restored value
// checked before a file is touched; the run's loop (run_scene) steps it.
class Run {
 public:
  Run(const Scene& scene, const RunOptions& options, RunResult& result)
      : scene_(scene), options_(options), result_(result), resumed_(options.resume) {
    outputs_ = make_outputs(scene, store_, probe_.get(), options.write_files, options.progress, clock_.session_start, *solver_);
    std::vector<CheckpointPart> parts = checkpoint_parts();
    if (resumed_) restore(parts);
    if (options.write_files || distribution_)  // every process of a distributed run takes part in a checkpoint
      add_checkpoint(outputs_, std::move(parts), options.checkpoint_every, solver_->time(), [this] {
        gather();
        if (!distribution_) return;
        distribution_->prepare_checkpoint(*solver_);
        solver_->count_over_processes();  // the solver part says the whole run's counts
      });
    open_files();
  }

  // One step: the solver's, or every process's share of it.
  StepReport step(double max_dt) {
    gathered_ = false;
    return distribution_ ? distribution_->step(*solver_, local_, max_dt) : solver_->step(max_dt);
  }
  // After a failure of this process alone (its output): the summary says what it last gathered.
  void failed_alone() {
    alone_ = true;
    result_.failed_alone = distribution_ != nullptr;
  }
  // Whether the loop ends here: in a distributed run, as the first process says.
  bool all_agree(bool leave) const { return distribution_ ? distribution_->first_says(leave) : leave; }

  Solver& solver() { return *solver_; }
  const ParticleStore& store() const { return store_; }
  const RunRecord& record() const { return record_; }
  bool resumed() const { return resumed_ != nullptr; }
  bool stopped_unstable() const { return record_.verdict() && scene_.stability.stop_when_unstable; }
  bool reached_end() const { return schedule_.reached_end(solver_->time()); }
  double next_output() const { return schedule_.next(solver_->time()); }
  const std::optional<std::string>& analysis_done() const { return analysis_done_; }

  // After a step: its row when it ends at an output time, the pictures due, and each output's
  // look at it.
  void after_step(const StepReport& step) {
    record_.after_step(step.dt, step.limit, store_.size());
    if (schedule_.is_output(solver_->time())) at_output_time();
    else if (schedule_.is_probe_time(solver_->time()))
      clock_.output([&] {
        gather();
        for (const auto& o : outputs_.list) o->sample(view_);
      });
    draw_pictures();
  }
  void outputs_step() {
    clock_.output([&] {
      for (const auto& o : outputs_.list) o->step(view_);
    });
  }
  // An output time's row and what the analysis makes of it: more pictures, or a reason to stop.
  void at_output_time() {
    clock_.output([&] { record_row(); });
    if (!probe_) return;
    analysis_done_ = probe_->finished(record_.rows().back().t, record_.rows().back().probe);
    schedule_.add_pictures(probe_->picture_times());
  }
  void draw_pictures() {
    clock_.output([&] {
      const std::vector<double> due = schedule_.pictures_due(solver_->time());
      // The analysis adds pictures from its measures: the first process's decide when all gather.
      if (!all_agree(!due.empty())) return;
      gather();
      for (const double t : due)
        for (const auto& o : outputs_.list) o->picture(view_, t);
    });
  }
  // The row of this moment, judged, and written by every output.
  void record_row() {
    gather();
    const auto removed = static_cast<std::size_t>(total(static_cast<double>(solver_->removed_at_outlets() + solver_->removed_escaped())));
    Row row{solver_->time(), solver_->steps(), record_.last_dt(), record_.last_limit(), measure_flow(store_, neighbours(), measures_),
            removed, total(solver_->drained_mass()), total(solver_->escaped_mass()), total(solver_->inflow_mass()),
            probe_ ? probe_->measure(store_, solver_->time()) : std::vector<double>{}};
    for (const std::string& said : record_.add(std::move(row), scene_.stability, energy_judged_))
      if (options_.progress) std::fprintf(stderr, "%ssph: %s\n", isatty(STDERR_FILENO) ? "\n" : "", said.c_str());
    result_.stable = result_.stable && !record_.verdict();
    if (folder_) folder_->check_intact();
    for (const auto& o : outputs_.list) o->record(view_);
  }
  // Stops with a checkpoint to resume from: interrupted, or paused at stop_at.
  void stop(bool paused) {
    if (outputs_.checkpoint) clock_.output([&] { outputs_.checkpoint->write(); });
    result_.interrupted = true;
    result_.paused = paused;
    result_.diagnosis = std::string(paused ? "paused" : "interrupted") + " at t = " + std::to_string(solver_->time()) + " s" +
                        (paused ? " (--stop-at)" : "");
  }

  // summary.json: the run's account and each output's part (the files drawn at the end, none
  // after an output failed: the folder is gone or the disk full), written last; a failure is
  // stated in it. A run that reached its end has nothing to resume; any other keeps its checkpoint.
  void finish(const ThreadGovernor& governor, int threads) {
    Json::Value& s = result_.summary;
    gather();
    summarise_run(scene_, *solver_, store_, record_, clock_, governor, threads, fluid_count_, wall_count_, result_, s);
    if (distribution_ && !alone_) {  // the processes' counts of their own particles, summed
      distribution_->summarise(s);
      for (const char* count : {"removed_at_outlets", "removed_escaped"}) s[count] = static_cast<Json::UInt64>(total(s[count].asDouble()));
      for (const char* mass : {"drained_mass", "escaped_mass"}) s[mass] = total(s[mass].asDouble());
      if (s.isMember("refinement"))
        for (const char* count : {"split_particles", "merged_groups"})
          s["refinement"][count] = static_cast<Json::UInt64>(total(s["refinement"][count].asDouble()));
      if (s.isMember("time_bins"))
        s["time_bins"]["particle_evaluations"] = static_cast<Json::UInt64>(total(s["time_bins"]["particle_evaluations"].asDouble()));
      for (const std::string& name : s["openings"].getMemberNames()) {
        Json::Value& o = s["openings"][name];
        for (const char* mass : {"mass_in", "mass_out"}) o[mass] = total(o[mass].asDouble());
        for (const char* count : {"particles_in", "particles_out"}) o[count] = static_cast<Json::UInt64>(total(o[count].asDouble()));
      }
    }
    const bool write_files = files_ && !result_.output_failed;
    try {
      if (write_files) folder_->check_intact();
      for (const auto& o : outputs_.list) o->finish(view_, s, write_files);
    } catch (const std::exception& e) {
      result_.output_failed = true;
      result_.diagnosis += (result_.diagnosis.empty() ? "" : "; ") + std::string("output failed: ") + e.what();
    }
    s["diagnosis"] = result_.diagnosis;
    s["output_failed"] = result_.output_failed;
    s["status"] = result_.paused        ? "paused"
                  : result_.interrupted ? "interrupted"
                  : result_.output_failed ? "output failed"
                  : !result_.diagnosis.empty() ? "stopped"
                                               : "done";
    if (files_) io::write_json(files_->file("summary.json"), s);  // recreates a removed folder to say so
    if (files_ && s["status"].asString() == "done" && files_->listed(checkpoint_file)) files_->remove(checkpoint_file);
  }

 private:
  // Every part of a checkpoint, named once: those restored as the run is built (the scene by
  // read_checkpoint), then the run's record, clock and schedule and the outputs' parts.
  std::vector<CheckpointPart> checkpoint_parts() {
    std::vector<CheckpointPart> parts{
        {"scene", [this](io::Archive& a) {
           Resumable{{}, scene_.effective_yaml, scene_.source, options_.checkpoint_every, solver_->time()}.persist(a);
         }},
        {particles_part, [this](io::Archive& a) { store_.persist(a); }},
        {solver_part, [this](io::Archive& a) { solver_->persist(a, distribution_ != nullptr); }}};
    if (distribution_) parts.push_back({processes_part, [this](io::Archive& a) { distribution_->persist(a); }});
    parts.insert(parts.end(), {
        {"run", [this](io::Archive& a) { record_.persist(a); }},
        {"timing", [this](io::Archive& a) { clock_.persist(a, solver_->profile()); }},
        {"schedule", [this](io::Archive& a) { schedule_.persist(a); }}});
    for (const auto& o : outputs_.list)
      if (!o->part().empty()) parts.push_back({o->part(), [&o = *o](io::Archive& a) { o.persist(a); }});
    return parts;
  }
  // The scene, the particles, the solver and, distributed, the processes' part.
  std::size_t parts_restored_as_built() const { return distribution_ ? 4 : 3; }

  void restore(const std::vector<CheckpointPart>& parts) {
    for (std::size_t k = parts_restored_as_built(); k < parts.size(); ++k) parts[k].persist(resumed_->part(std::string(parts[k].name)));
    const double t = solver_->time();
    if (!(t >= 0.0 && t <= scene_.end_time + 1e-9 * scene_.output.interval))
      resumed_->part(solver_part).refuse("the time " + std::to_string(t) + " s, outside this scene's run to " + std::to_string(scene_.end_time) + " s");
    record_.resumed_at(t);
    result_.stable = !record_.verdict();
  }

  // The folder (locked, cleaned and watched while the run writes into it) and every output's
  // files; a failure here is said in a summary of its own.
  void open_files() {
    if (!options_.write_files) return;
    folder_.emplace(options_.out_dir, resumed_ ? EarlierOutput::resume : options_.overwrite ? EarlierOutput::overwrite : EarlierOutput::refuse);
    files_ = &folder_->files();
    try {
      io::write_file_atomic(files_->file("scene_as_run.yaml"), scene_.effective_yaml);
      for (const auto& o : outputs_.list) o->start(files_, resumed_ != nullptr);
      // After a SIGKILL it says why there is no summary.
      write_status("running", "no summary: the run is still going, or was killed before its end (diagnostics.csv holds what it reached)");
    } catch (const std::exception& e) {  // nothing ran: the summary says why, and the caller is told
      write_status("output failed", std::string("output failed before the first step: ") + e.what());
      throw;
    }
  }
  // The scene's particles, refused before a particle is made when the run would not fit.
  static BuiltScene build(const Scene& scene, const RunOptions& options) {
    refuse_if_too_big(estimate_run(scene), available_memory_bytes(),
                      options.write_files ? std::min(options.disk_budget, available_disk_bytes(options.out_dir))
                                          : std::numeric_limits<double>::infinity());
    return build_scene(scene);
  }
  // The solver of the built particles, or of those the checkpoint holds.
  std::unique_ptr<Solver> start_solver() {
    if (distribution_) return start_distributed();
    if (!resumed_) return std::make_unique<Solver>(store_, built_.solver);
    restore_particles(store_, resumed_->part(particles_part));
    return std::make_unique<Solver>(store_, built_.solver, resumed_->part(solver_part));
  }
  // This process's share of the particles and its solver.
  std::unique_ptr<Solver> start_distributed() {
    if (!resumed_) return start_distributed_solver(*distribution_, store_, local_, built_.solver);
    if (!resumed_->has_part(processes_part))
      throw io::ArchiveError("the checkpoint is of a run of one process: resume it with one (sph resume, without mpirun)");
    restore_particles(store_, resumed_->part(particles_part));
    return resume_distributed_solver(*distribution_, store_, local_, built_.solver, resumed_->part(processes_part));
  }
  // The processes' particles gathered into store_, once a step, for the outputs and measures.
  void gather() {
    if (!distribution_ || gathered_ || alone_) return;
    distribution_->gather(local_, store_);
    gathered_ = true;
    searched_gathered_ = false;
  }
  // The measures' lists: the solver's, or the gathered particles', searched when first asked for
  // (a probe sample or a picture needs none).
  const NeighbourList& neighbours() {
    if (!distribution_) return solver_->neighbours();
    if (!searched_gathered_) search_neighbours(store_, built_.solver, gathered_neighbours_);
    searched_gathered_ = true;
    return gathered_neighbours_;
  }
  // A count of this process's own particles, over every process (on every one).
  double total(double value) const { return distribution_ ? distribution_->sum(value) : value; }
  // A summary that says only how the run stands, until the full one replaces it at the end.
  void write_status(const char* status, const std::string& diagnosis) {
    Json::Value summary;
    summary["scene"] = scene_.name;
    summary["status"] = status;
    summary["output_failed"] = std::string(status) == "output failed";
    summary["diagnosis"] = diagnosis;
    io::write_json(files_->file("summary.json"), summary);
  }

  const Scene& scene_;
  const RunOptions& options_;
  RunResult& result_;
  io::Checkpoint* const resumed_;
  BuiltScene built_ = build(scene_, options_);
  ParticleStore& store_ = built_.particles;
  const std::size_t fluid_count_ = store_.count(ParticleKind::fluid), wall_count_ = store_.count(ParticleKind::wall);
  // A distributed run: store_ holds the gathered particles, local_ this process's share and halo.
  Distribution* const distribution_ = options_.distribution && options_.distribution->size() > 1 ? options_.distribution : nullptr;
  ParticleStore local_;
  NeighbourList gathered_neighbours_;
  bool gathered_ = false, searched_gathered_ = false;
  bool alone_ = false;  // this process failed on its own: the others wait in a step, so nothing is gathered
  const std::unique_ptr<Solver> solver_ = start_solver();
  const std::unique_ptr<AnalysisProbe> probe_ = make_analysis_probe(scene_);
  const FlowMeasureOptions measures_ = flow_measure_options(scene_);
  const bool energy_judged_ = energy_conserved(scene_, built_.solver);
  RunRecord record_{probe_ ? probe_->columns().size() : 0, scene_.solver.time_step.adaptive};
  OutputSchedule schedule_{scene_};
  RunClock clock_;
  RunOutputs outputs_;
  std::optional<OutputFolder> folder_;
  io::OutputDirectory* files_ = nullptr;  // every file the run writes is named here
  std::optional<std::string> analysis_done_;
  const RunView view_{scene_, store_, *solver_, record_};
};

}  // namespace

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  RunResult result;
  Run run(scene, options, result);
  const int allowed_threads = omp_get_max_threads();
  ThreadGovernor governor(allowed_threads, options.adapt_threads);
  try {
    if (!run.resumed()) {
      run.at_output_time();
      run.draw_pictures();
      if (run.stopped_unstable()) result.diagnosis = "unstable at the start: " + run.record().verdict()->describe();
      if (run.analysis_done()) result.ended_by = *run.analysis_done();
    }
    while (!run.all_agree(run.stopped_unstable() || run.analysis_done() || run.reached_end())) {
      if (run.all_agree(options.stop_requested && options.stop_requested->load())) {
        run.stop(false);
        break;
      }
      const Clock::time_point step_start = Clock::now();
      const StepReport step = run.step(run.next_output() - run.solver().time());
      governor.after_step(std::chrono::duration<double>(Clock::now() - step_start).count(), run.store().size());
      run.after_step(step);
      // Every process leaves the loop where the first does (its measures decide).
      if (!run.all_agree(run.analysis_done() || run.stopped_unstable() || run.reached_end() || run.solver().time() >= options.stop_at)) {
        run.outputs_step();
        continue;
      }
      if (run.analysis_done()) result.ended_by = *run.analysis_done();
      else if (run.stopped_unstable()) result.diagnosis = "unstable: " + run.record().verdict()->describe();
      else if (!run.reached_end()) run.stop(true);  // paused at stop_at
      break;
    }
  } catch (const SimulationError& e) {
    result.stable = false;
    result.diagnosis = e.what();
    try {
      run.record_row();  // the state that failed the check, for a look in ParaView
    } catch (const std::exception& output) {
      result.diagnosis += std::string("; its output failed too: ") + output.what();
    }
  } catch (const std::runtime_error& e) {  // the writers' errors: the disk full, the folder gone
    result.output_failed = true;
    result.diagnosis = std::string("output failed: ") + e.what();
    run.failed_alone();
  } catch (const std::bad_alloc&) {  // what was written stays, and the summary says why it ends here
    result.diagnosis = "out of memory at t = " + std::to_string(run.solver().time()) + " s (" + std::to_string(run.store().size()) + " particles)";
    run.failed_alone();
  } catch (const std::exception& e) {  // a bug: stop with what was written, and say so
    result.diagnosis = std::string("internal error (please report it): ") + e.what();
    run.failed_alone();
  }
  omp_set_num_threads(allowed_threads);  // the caller's setting, whatever the governor chose last
  run.finish(governor, allowed_threads);
  return result;
}

}  // namespace sph
