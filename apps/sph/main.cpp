// sph: the command line of sph2d. Thin by design: it reads the command line and the scene, hands
// them to run_scene(), and reports. All physics lives in src/.
//
//   sph run SCENE [--out DIR] [--threads N] [--set key=value ...] [--disk-budget GB] [--overwrite]
//                 [--checkpoint-every T] [--stop-at T] [--quiet]
//   sph resume DIR [--threads N] [--checkpoint-every T] [--stop-at T] [--quiet]
//   sph check SCENE [--set key=value ...] [--out DIR] [--disk-budget GB] [--processes N]
//   sph scenes
//   sph keys                            (every scene key, from the parser)
//   sph init SCENE > my_case.yaml
//   sph compare RUN_DIR... [--picture pressure_t0.400.png --out side_by_side.png]
//   sph split-error --kernel K [--out DIR]
//   sph study SCENE --sweep key=v1,v2 [--sweep ...] [--set key=value ...] [--error PATH ...] [--repeats K] [--out DIR]
//   sph study STUDY.yaml                (docs/studies/: a study described in a file)
//   mpirun -np N sph run SCENE ...      (a build with SPH_MPI: the run over N processes)

#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "sph/kernels/kernels.hpp"
#include "sph/runner/check.hpp"
#include "sph/runner/output_folder.hpp"
#include "sph/runner/report.hpp"
#include "sph/runner/run.hpp"
#include "sph/runner/split_error_map.hpp"
#include "sph/runner/study.hpp"
#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/key_reference.hpp"
#include "sph/solver/distribution.hpp"
#ifdef SPH_WITH_MPI
#include <mpi.h>

#include "sph/distributed/mpi_distribution.hpp"
#endif

namespace {

// The processes mpirun started, in a build with MPI; otherwise, and when this process was started
// alone, just this one: MPI is not even initialised, so the serial run is untouched.
class Processes {
 public:
#ifdef SPH_WITH_MPI
  Processes(int& argc, char**& argv) {
    if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK")) return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);  // OpenMP threads, MPI from the main one
    initialised_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (size > 1) distribution_ = std::make_unique<sph::MpiDistribution>(MPI_COMM_WORLD);
  }
  ~Processes() {
    distribution_.reset();  // Zoltan's state, before MPI ends
    if (initialised_) MPI_Finalize();
  }
  [[noreturn]] void abort(int code) {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
  }
#else
  Processes(int&, char**&) {}
  [[noreturn]] void abort(int code) { std::exit(code); }
#endif
  Processes(const Processes&) = delete;
  Processes& operator=(const Processes&) = delete;
  sph::Distribution* distribution() { return distribution_.get(); }
  bool many() const { return distribution_ != nullptr; }
  bool first() const { return rank_ == 0; }
  int rank() const { return rank_; }

 private:
  bool initialised_ = false;
  int rank_ = 0;
  std::unique_ptr<sph::Distribution> distribution_;
};

std::atomic<bool> stop_requested{false};
std::atomic<int> stop_signal{0};
void request_stop(int signal) {
  stop_signal = signal;
  stop_requested = true;
}

std::filesystem::path output_dir(const std::filesystem::path& out, const sph::Scene& scene) {
  return out.empty() ? std::filesystem::path("out") / scene.name : out;
}

struct RunFlags {
  int threads = 0;
  double disk_budget = std::numeric_limits<double>::infinity();  // [bytes]
  bool overwrite = false, quiet = false, fixed_threads = false;
  double checkpoint_every = 0.0, stop_at = std::numeric_limits<double>::infinity();
};

// Runs (or, with `resume`, continues) the scene into `dir` and reports; returns the exit code. Over
// several processes the first writes and reports, and the others only step.
int run(const sph::Scene& scene, const std::filesystem::path& dir, const RunFlags& flags, sph::io::Checkpoint* resume,
        Processes& processes) {
  if (flags.threads > 0) omp_set_num_threads(flags.threads);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  const bool reports = processes.first();
  if (!flags.quiet && reports)
    std::fprintf(stderr, "sph: %s (%s) -> %s, %d threads%s\n", scene.name.c_str(), scene.source.c_str(), dir.c_str(),
                 omp_get_max_threads(),
                 processes.many() ? (" a process, " + std::to_string(processes.distribution()->size()) + " processes").c_str() : "");
  sph::RunOptions options{dir, reports, !flags.quiet && reports, &stop_requested, flags.disk_budget, flags.overwrite};
  options.checkpoint_every = flags.checkpoint_every;
  options.stop_at = flags.stop_at;
  options.resume = resume;
  options.adapt_threads = !flags.fixed_threads;
  options.distribution = processes.distribution();
  const sph::RunResult result = sph::run_scene(scene, options);
  if (result.failed_alone) {  // the others wait for this one in a step
    std::fprintf(stderr, "sph: process %d stopped: %s\n", processes.rank(), result.diagnosis.c_str());
    processes.abort(1);
  }
  if (!reports) return result.paused || result.diagnosis.empty() ? 0 : result.interrupted ? 128 + SIGINT : 3;
  const Json::Value& s = result.summary;
  std::fprintf(stderr, "sph: %s: %llu fluid + %llu wall particles, %llu steps to t = %.4g s in %.1f s (%.3g particle-steps/s)\n",
               result.paused ? "paused" : result.interrupted ? "interrupted" : result.output_failed ? "OUTPUT FAILED" : !result.diagnosis.empty() ? "UNSTABLE"
                                  : result.stable ? "done" : "done, flagged",
               static_cast<unsigned long long>(s["fluid_particles"].asUInt64()),
               static_cast<unsigned long long>(s["wall_particles"].asUInt64()),
               static_cast<unsigned long long>(s["steps"].asUInt64()), s["sim_time"].asDouble(),
               s["wall_seconds"].asDouble(), s["particle_steps_per_second"].asDouble());
  if (!result.ended_by.empty()) std::fprintf(stderr, "sph: ended: %s\n", result.ended_by.c_str());
  if (result.paused) std::fprintf(stderr, "sph: %s\n", result.diagnosis.c_str());
  else if (!result.diagnosis.empty()) std::fprintf(stderr, "sph: stopped: %s\n", result.diagnosis.c_str());
  else if (s.isMember("instability")) std::fprintf(stderr, "sph: flagged: %s\n", s["instability"]["text"].asCString());
  const Json::Value& v = s["validation"];
  if (v.isMember("front_vs_T") && v["front_vs_T"]["points"].asUInt() == 0) {
    std::fprintf(stderr, "sph: Martin & Moyce: nothing compared (the run ended before the experiment's first point)\n");
  } else if (v.isMember("front_vs_T")) {
    std::fprintf(stderr,
                 "sph: Martin & Moyce front Z(T): RMS %.3f L, max %.3f L (%u points); after a delay of %.3f in T: RMS %.3f L\n"
                 "sph: Martin & Moyce height H(tau): RMS %.3f, max %.3f (%u points)\n",
                 v["front_vs_T"]["rms"].asDouble(), v["front_vs_T"]["max"].asDouble(), v["front_vs_T"]["points"].asUInt(),
                 v["front_vs_T_best_delay"]["delay"].asDouble(), v["front_vs_T_best_delay"]["rms"].asDouble(),
                 v["height_vs_tau"]["rms"].asDouble(), v["height_vs_tau"]["max"].asDouble(),
                 v["height_vs_tau"]["points"].asUInt());
  } else if (v.isObject()) {  // an analytic benchmark: each error norm's history
    for (const std::string& name : v.getMemberNames())
      if (v[name].isObject() && v[name].isMember("max_over_time"))
        std::fprintf(stderr, "sph: %s (%s): %.3g at t = %.4g s, largest %.3g\n", name.c_str(),
                     v["reference"].asCString(), v[name]["final"].asDouble(), v[name]["final_time"].asDouble(),
                     v[name]["max_over_time"].asDouble());
  }
  if (s.isMember("time_shares")) {  // the largest first
    std::vector<std::pair<double, std::string>> shares;
    for (const std::string& part : s["time_shares"].getMemberNames()) shares.emplace_back(s["time_shares"][part].asDouble(), part);
    std::sort(shares.rbegin(), shares.rend());
    std::string line;
    for (const auto& [share, part] : shares)
      if (share >= 0.005) line += (line.empty() ? "" : ", ") + part + " " + std::to_string(static_cast<int>(std::lround(100.0 * share))) + " %";
    std::fprintf(stderr, "sph: time: %s\n", line.c_str());
  }
  std::fprintf(stderr, "sph: output in %s (particles.pvd for ParaView, diagnostics.csv, summary.json, *.png)\n", dir.c_str());
  if (result.interrupted && processes.many())
    std::fprintf(stderr, "sph: continue it with: mpirun -np %d sph resume %s\n", processes.distribution()->size(), dir.c_str());
  else if (result.interrupted)
    std::fprintf(stderr, "sph: continue it with: sph resume %s\n", dir.c_str());
  // 3: stopped unstable; a run that went on past a broken limit (on_unstable: continue) finished.
  // Interrupted: 128 + the signal, as a shell reports it (130 for Ctrl-C, 143 for SIGTERM).
  if (result.paused) return 0;
  if (result.interrupted) return 128 + (stop_signal.load() ? stop_signal.load() : SIGINT);
  if (result.output_failed) return 1;
  return result.diagnosis.empty() ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  Processes processes(argc, argv);
  CLI::App app{"sph2d: weakly-compressible SPH for free-surface flows (2D)"};
  app.require_subcommand(1);

  std::string scene;
  std::filesystem::path out;
  std::vector<std::string> sets;
  RunFlags flags;
  double disk_budget_gb = std::numeric_limits<double>::infinity();
  // More threads than cores only slow a run: every parallel region's barrier waits for a thread
  // that has lost its core.
  const CLI::Validator thread_count(
      [](std::string& value) -> std::string {
        const int cores = omp_get_num_procs();
        int n = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), n);
        if (error != std::errc() || end != value.data() + value.size() || n < 1 || n > cores)
          return "expected a whole number from 1 to this machine's " + std::to_string(cores) + " cores, got '" + value + "'";
        return "";
      },
      "1 to the number of cores");
  CLI::App* run_cmd = app.add_subcommand("run", "run a scene (a YAML file or a built-in name)");
  run_cmd->add_option("scene", scene, "scene file or built-in scene name (see: sph scenes)")->required();
  run_cmd->add_option("--out", out, "output directory (default: out/<scene name>)");
  run_cmd->add_option("--threads", flags.threads, "the most OpenMP threads (default: all cores); fewer while fewer are faster")
      ->check(thread_count);
  run_cmd->add_flag("--fixed-threads", flags.fixed_threads, "always all --threads, even when fewer would be faster (scaling measurements)");
  run_cmd->add_option("--set", sets, "override a scene key, e.g. --set kernel=cubic --set end_time=0.5");
  run_cmd->add_option("--disk-budget", disk_budget_gb, "the most the output may take [GB] (default: the free space)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_flag("--overwrite", flags.overwrite, "replace an earlier run's output in --out (refused otherwise)");
  run_cmd->add_flag("--quiet", flags.quiet, "no progress line");
  const auto add_checkpoint_options = [&](CLI::App* cmd) {
    cmd->add_option("--checkpoint-every", flags.checkpoint_every,
                    "write checkpoint.bin every T s of simulated time (it is also written when a run is interrupted)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--stop-at", flags.stop_at, "pause at simulated time T with a checkpoint (sph resume continues)")
        ->check(CLI::NonNegativeNumber);
  };
  add_checkpoint_options(run_cmd);

  std::filesystem::path resume_dir;
  CLI::App* resume_cmd = app.add_subcommand("resume", "continue a run from the checkpoint in its folder");
  resume_cmd->add_option("dir", resume_dir, "the run's output folder")->required()->check(CLI::ExistingDirectory);
  resume_cmd->add_option("--threads", flags.threads, "the most OpenMP threads (default: all cores)")->check(thread_count);
  resume_cmd->add_flag("--fixed-threads", flags.fixed_threads, "always all --threads");
  resume_cmd->add_flag("--quiet", flags.quiet, "no progress line");
  add_checkpoint_options(resume_cmd);

  CLI::App* check_cmd = app.add_subcommand(
      "check", "validate a scene without running it: particle counts, memory, first dt, steps, output size");
  check_cmd->add_option("scene", scene, "scene file or built-in scene name")->required();
  check_cmd->add_option("--set", sets, "override a scene key, as for run");
  check_cmd->add_option("--out", out, "the output directory the run would use (for the free space)");
  check_cmd->add_option("--disk-budget", disk_budget_gb, "the most the output may take [GB]")->check(CLI::PositiveNumber);
  int check_processes = 1;
  check_cmd->add_option("--processes", check_processes, "also each process's particles and memory over N processes (mpirun -np N)")
      ->check(CLI::Range(1, 1 << 16));

  CLI::App* scenes_cmd = app.add_subcommand("scenes", "list the built-in scenes");
  CLI::App* keys_cmd = app.add_subcommand("keys", "print every scene key: what it takes, its default and its rules (Markdown)");
  std::string init_scene;
  CLI::App* init_cmd = app.add_subcommand("init", "print a built-in scene as a YAML file to start from");
  init_cmd->add_option("scene", init_scene, "built-in scene name")->required();

  std::vector<std::filesystem::path> compare_runs;
  std::string compare_picture;
  std::filesystem::path compare_out = "comparison.png";
  CLI::App* compare_cmd = app.add_subcommand("compare", "tabulate finished runs (Markdown) and lay their pictures side by side");
  compare_cmd->add_option("runs", compare_runs, "run output directories")->required()->check(CLI::ExistingDirectory);
  compare_cmd->add_option("--picture", compare_picture, "a picture every run wrote, e.g. pressure_t0.400.png");
  compare_cmd->add_option("--out", compare_out, "where the side-by-side picture goes");

  std::string split_kernel = "gaussian";
  std::filesystem::path split_out = "out/split_error";
  double split_h_over_dp = 1.3;
  CLI::App* split_cmd =
      app.add_subcommand("split-error", "the kernel-gradient error (35) of splitting over (eta, alpha), and its optimum");
  split_cmd->add_option("--kernel", split_kernel, sph::kernel_name_list())
      ->check(CLI::IsMember(std::vector<std::string>(sph::kernel_names().begin(), sph::kernel_names().end())));
  split_cmd->add_option("--out", split_out, "where the CSV and the PNG map go (default: out/split_error)");
  split_cmd->add_option("--h-over-dp", split_h_over_dp, "h / dp of the parent (default: 1.3)")->check(CLI::PositiveNumber);

  std::string study_source;
  std::vector<std::string> study_sweeps, study_errors;
  std::string study_curve_over;
  CLI::App* study_cmd = app.add_subcommand(
      "study", "run the product of sweeps over scene keys and tabulate and plot error against run time");
  study_cmd->add_option("scene", study_source, "a scene (file or built-in name) or a study file (docs/studies/)")->required();
  study_cmd->add_option("--sweep", study_sweeps, "key=v1,v2,...: one axis of the study (repeatable)");
  study_cmd->add_option("--set", sets, "override a scene key in every run");
  study_cmd->add_option("--out", out, "the study's folder (default: out/studies/<scene>)");
  study_cmd->add_option("--threads", flags.threads, "OpenMP threads (default: all cores)")->check(thread_count);
  study_cmd->add_option("--curve-over", study_curve_over, "the axis each curve of the plot runs over (default: resolution)");
  study_cmd->add_option("--error", study_errors, "a validation number to plot (dotted path; repeatable)");
  int study_repeats = 1;
  study_cmd->add_option("--repeats", study_repeats, "runs of each point, timed as their median (default: the file's, else 1)")
      ->check(CLI::Range(1, sph::max_study_repeats));

  CLI11_PARSE(app, argc, argv);
  try {
    flags.disk_budget = disk_budget_gb * 1e9;
    if (processes.many() && !*run_cmd && !*resume_cmd) {  // every process is told alike: the first says it
      if (processes.first()) std::fprintf(stderr, "sph: only sph run and sph resume run over processes; start the others alone\n");
      return 2;
    }
    if (*run_cmd) {
      const sph::SceneText text = sph::load_scene_text(scene);
      const sph::Scene parsed = sph::parse_scene(text.yaml, text.source, sets);
      return run(parsed, output_dir(out, parsed), flags, nullptr, processes);
    }
    if (*resume_cmd) {
      sph::Resumable r = sph::read_checkpoint(resume_dir);
      const sph::Scene parsed = sph::parse_scene(r.scene_yaml, r.scene_source);
      if (resume_cmd->count("--checkpoint-every") == 0) flags.checkpoint_every = r.checkpoint_every;
      if (!flags.quiet) std::fprintf(stderr, "sph: resuming at t = %.6g s\n", r.time);
      return run(parsed, resume_dir, flags, &r.checkpoint, processes);
    }
    if (*check_cmd) {
      const sph::SceneText text = sph::load_scene_text(scene);
      const sph::Scene parsed = sph::parse_scene(text.yaml, text.source, sets);
      std::fputs(sph::check_scene(parsed, output_dir(out, parsed), disk_budget_gb * 1e9, check_processes).c_str(), stdout);
      return 0;
    }
    if (*keys_cmd) {
      std::fputs(sph::key_reference(sph::key_catalogue()).c_str(), stdout);
      return 0;
    }
    if (*scenes_cmd) {
      for (const sph::BuiltinScene& s : sph::builtin_scenes())
        std::printf("%-16s %s\n", std::string(s.name).c_str(), std::string(s.summary).c_str());
      return 0;
    }
    if (*compare_cmd) {
      std::fputs(sph::comparison_table(compare_runs).c_str(), stdout);
      if (!compare_picture.empty()) {
        sph::compose_pictures(compare_runs, compare_picture, compare_out);
        std::fprintf(stderr, "sph: wrote %s\n", compare_out.c_str());
      }
      return 0;
    }
    if (*split_cmd) {
      const auto optima = sph::write_split_error_map(split_kernel, split_out, 60, split_h_over_dp);
      const sph::SplitError paper = sph::split_error(sph::make_kernel(split_kernel), 0.5, 0.5, split_h_over_dp);
      std::printf("%s, h = %.3g dp: relative kernel-gradient error (35), E1 + E2, at the best eta for each alpha\n"
                  "(it falls to 0 as alpha -> 1, eta -> 0, where nothing is refined):\n",
                  split_kernel.c_str(), split_h_over_dp);
      for (const sph::SplitError& e : optima)
        std::printf("  alpha %.1f: eta %.3f, E %.4g (unrefined neighbours %.4g, refined %.4g)\n", e.alpha, e.eta,
                    e.total(), e.unrefined, e.refined);
      const sph::SplitError& half = optima[4];
      std::printf("at alpha = 0.5 the paper's eta = 0.5 gives E %.4g, %.2fx the optimum (eta %.3f)\n", paper.total(),
                  paper.total() / half.total(), half.eta);
      std::fprintf(stderr, "sph: wrote %s/split_error_%s.csv, _optimum.csv and .png\n", split_out.c_str(),
                   split_kernel.c_str());
      return 0;
    }
    if (*study_cmd) {
      sph::Study study;
      if (sph::is_study_file(study_source)) {
        study = sph::read_study_file(study_source);
      } else {
        study.scene = study_source;
        study.out = std::filesystem::path("out/studies") / std::filesystem::path(study_source).stem();
      }
      if (study_cmd->count("--curve-over") > 0) study.curve_over = study_curve_over;  // over a study file's too
      for (const std::string& sweep : study_sweeps) study.axes.push_back(sph::parse_sweep(sweep));
      study.sets.insert(study.sets.end(), sets.begin(), sets.end());
      if (!study_errors.empty()) study.errors = study_errors;
      if (study_cmd->count("--repeats") > 0) study.repeats = study_repeats;
      if (!out.empty()) study.out = out;
      if (flags.threads > 0) omp_set_num_threads(flags.threads);
      std::signal(SIGINT, request_stop);
      std::signal(SIGTERM, request_stop);
      const sph::StudyOutcome o = sph::run_study(study, &stop_requested);
      std::fprintf(stderr, "sph study: %zu ran, %zu finished before, %zu failed%s; %s/study.csv%s\n", o.ran, o.skipped,
                   o.failed, o.interrupted ? ", interrupted (the same command continues it)" : "", study.out.c_str(),
                   o.plotted ? ", error_vs_runtime.png" : " (no plot: no validation numbers, or gnuplot missing)");
      return o.interrupted ? 128 + (stop_signal.load() ? stop_signal.load() : SIGINT) : 0;
    }
    if (*init_cmd) {
      const auto s = sph::find_builtin_scene(init_scene);
      if (!s) throw sph::SceneError("no built-in scene '" + init_scene + "' (sph scenes lists them)");
      std::fwrite(s->yaml.data(), 1, s->yaml.size(), stdout);
      return 0;
    }
  } catch (const sph::SceneError& e) {  // every process reads the same scene: the first says it
    if (processes.first()) std::fprintf(stderr, "sph: scene error: %s\n", e.what());
    return 2;
  } catch (const sph::io::ArchiveError& e) {
    std::fprintf(stderr, "sph: cannot resume: %s\n", e.what());
    if (processes.many()) processes.abort(2);
    return 2;
  } catch (const sph::OutputFolderError& e) {  // the first process's folder: the others would wait for it
    std::fprintf(stderr, "sph: %s\n", e.what());
    if (processes.many()) processes.abort(2);
    return 2;
  } catch (const std::exception& e) {
    if (!processes.many()) {
      std::fprintf(stderr, "sph: error: %s\n", e.what());
      return 1;
    }
    // It may be this process's alone (its particles), and the others would wait for it.
    std::fprintf(stderr, "sph: error on process %d: %s\n", processes.rank(), e.what());
    processes.abort(1);
  }
  return 0;
}
