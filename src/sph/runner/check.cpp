#include "sph/runner/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sph/scene/size_estimate.hpp"
#include "sph/solver/distribution.hpp"
#include "sph/solver/solver.hpp"
#include "sph/time/time_step.hpp"

namespace sph {

namespace {

std::string line(const char* format, auto... values) {
  char text[400];
  std::snprintf(text, sizeof text, format, values...);
  return text;
}

// The bins the first coarse step would use, and what they save against every particle at the
// finest step.
std::string describe_bins(const ParticleStore& store, const Solver& solver, const SolverOptions& o) {
  ParticleStore binned = store;
  ParticleSteps steps;
  particle_time_steps(binned, o.time_step, o.eos, steps);
  const BinChoice bins = assign_time_bins(binned, steps, solver.neighbours(), *o.time_bins);
  std::string counts;
  double evaluations = 0.0;
  const std::vector<std::size_t> per_bin = bin_counts(binned);
  for (std::size_t k = 0; k < per_bin.size(); ++k) {
    counts += (k ? ", " : "") + std::to_string(per_bin[k]);
    evaluations += std::ldexp(static_cast<double>(per_bin[k]), static_cast<int>(k));
  }
  const double finest = static_cast<double>(binned.size()) * std::ldexp(1.0, bins.depth);
  return line("  bins:      coarse dt %.3g s in %d sub-steps; particles by bin (dt, dt/2, ...): %s; %.3g evaluations a coarse step, %.2f of every particle at the finest step\n",
              bins.dt, 1 << bins.depth, counts.c_str(), evaluations, evaluations / finest);
}

// Over `processes`: each one's particles and halo, as the partition would cut the initial state,
// and the memory that takes: its share of the run's, and the copy of every particle's fields
// that each process keeps for the outputs (solver/distribution.hpp).
std::string describe_processes(const ParticleStore& store, const Solver& solver, const RunEstimate& e, int processes) {
  const double h_max = *std::max_element(store.h.begin(), store.h.end());
  const double width = static_cast<double>(solver.halo_depth()) * kernel_support(solver.options().kernel) * h_max;
  const std::vector<ProcessShare> shares = estimate_shares(store, processes, width);
  double field_bytes = 0.0;  // a particle's, in the store
  store.for_each_field([&](std::string_view, const auto& values) { field_bytes += sizeof(values[0]); });
  const double n = static_cast<double>(store.size()), gathered = field_bytes * n;
  std::string own, memory;
  double largest = 0.0;
  for (const ProcessShare& share : shares) {
    const double held = static_cast<double>(share.own + share.halo);
    const double bytes = (e.memory_bytes - gathered) * held / n + gathered;  // the run's memory is the store's and more
    largest = std::max(largest, bytes);
    own += line("%s%zu + %zu", own.empty() ? "" : ", ", share.own, share.halo);
  }
  return line("  processes: %d: own + halo particles %s (a halo %zu supports of the largest h deep); about %.3g MB for the "
              "largest process, %.3g MB of it the copy of every particle that each keeps for the outputs\n",
              processes, own.c_str(), solver.halo_depth(), largest / 1e6, gathered / 1e6);
}

}  // namespace

std::string check_scene(const Scene& scene, const std::filesystem::path& out_dir, double disk_budget, int processes) {
  const RunEstimate e = estimate_run(scene);
  const double memory = available_memory_bytes(), disk = std::min(disk_budget, available_disk_bytes(out_dir));
  refuse_if_too_big(e, memory, disk);

  BuiltScene built = build_scene(scene);
  const ParticleStore& store = built.particles;
  const std::size_t fluid = store.count(ParticleKind::fluid), walls = store.count(ParticleKind::wall),
                    layer = store.count(ParticleKind::outlet), buffer = store.count(ParticleKind::buffer);
  Solver solver(built.particles, built.solver);  // evaluates the initial state: the first step's limits
  const TimeStepChoice first = choose_time_step(store, built.solver.time_step, built.solver.eos);

  std::string report = "sph check: " + scene.name + " (" + scene.source + ") is valid\n";
  report += line("  particles: %zu fluid, %zu wall, %zu outflow layer, %zu open-boundary buffer (estimated from the scene: %.0f, %.0f, %.0f, %.0f)%s\n",
                 fluid, walls, layer, buffer, e.fluid_particles, e.wall_particles, e.outlet_particles, e.buffer_particles,
                 e.split_daughters > 0 ? line("; splitting may add up to %.0f", e.split_daughters).c_str() : "");
  report += line("  memory:    about %.3g MB (%.0f neighbours a particle, %.3g MB for the sheet of pictures; %.3g GB available)\n",
                 e.memory_bytes / 1e6, e.neighbours, e.picture_bytes / 1e6, memory / 1e9);
  report += line("  first dt:  %.3g s (%s limit): %.3g steps to end_time = %g s if it held\n", first.dt,
                 std::string(to_string(first.limit)).c_str(), scene.end_time / first.dt, scene.end_time);
  if (built.solver.time_bins) report += describe_bins(store, solver, built.solver);
  if (processes > 1) report += describe_processes(store, solver, e, processes);
  report += line("  output:    %.0f output times (every %g s), about %.3g MB (VTK %s, %zu pictures, movie %s); %.3g GB free for %s\n",
                 e.frames, scene.output.interval, e.disk_bytes / 1e6, scene.output.vtk ? "on" : "off",
                 scene.output.picture_times.size(), scene.output.movie ? "on" : "off", disk / 1e9, out_dir.c_str());
  return report;
}

}  // namespace sph
