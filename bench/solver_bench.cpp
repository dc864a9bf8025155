// A whole solver step on the built-in dam break: neighbour search, pair table, rates, momentum and
// integration, per kernel, at 3200 and 12800 fluid particles, on 1 and 2 threads. Reports
// particle-steps per second, the unit DESIGN.md's comparison with DualSPHysics uses.
// dam_break_refined: the Gaussian dam break with its bottom tenth (the lowest 0.2 L of the
// column, 10 % of the fluid) in a refinement zone, against the same scene without it.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/scene.hpp"

namespace {

void BM_DamBreakStep(benchmark::State& state, const char* kernel, bool refined) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  std::vector<std::string> sets{std::string("kernel=") + kernel, "resolution=" + std::to_string(state.range(0))};
  if (refined) sets.emplace_back("refinement.zones=[{rectangle: [0, 0, L, 0.2*L]}]");
  const sph::Scene scene = sph::parse_scene(std::string(sph::find_builtin_scene("dam_break")->yaml), "dam_break", sets);
  sph::BuiltScene built = sph::build_scene(scene);
  sph::Solver solver(built.particles, built.solver);
  for (int k = 0; k < 200; ++k) solver.step();  // past the start, into the collapse
  for (auto _ : state) solver.step();
  const double particles = static_cast<double>(built.particles.size());
  state.counters["particles"] = particles;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(particles * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void arguments(benchmark::internal::Benchmark* b) {
  for (long resolution : {40, 80})
    for (long threads : {1, 2}) b->Args({resolution, threads});
  b->ArgNames({"resolution", "omp_threads"})->UseRealTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(BM_DamBreakStep, gaussian, "gaussian", false)->Apply(arguments);
BENCHMARK_CAPTURE(BM_DamBreakStep, cubic, "cubic", false)->Apply(arguments);
BENCHMARK_CAPTURE(BM_DamBreakStep, wendland, "wendland", false)->Apply(arguments);
BENCHMARK_CAPTURE(BM_DamBreakStep, gaussian_refined, "gaussian", true)->Apply(arguments);

}  // namespace

BENCHMARK_MAIN();
