// A whole solver step on the built-in dam break: neighbour search, pair table, rates, momentum and
// integration, per kernel, at 3200 and 12800 fluid particles, on 1 and 2 threads. Reports
// particle-steps per second, the unit DESIGN.md's comparison with DualSPHysics uses.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/scene.hpp"

namespace {

void BM_DamBreakStep(benchmark::State& state, const char* kernel) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const std::string resolution = "resolution=" + std::to_string(state.range(0));
  const sph::Scene scene = sph::parse_scene(std::string(sph::find_builtin_scene("dam_break")->yaml), "dam_break",
                                            {std::string("kernel=") + kernel, resolution});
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

BENCHMARK_CAPTURE(BM_DamBreakStep, gaussian, "gaussian")->Apply(arguments);
BENCHMARK_CAPTURE(BM_DamBreakStep, cubic, "cubic")->Apply(arguments);
BENCHMARK_CAPTURE(BM_DamBreakStep, wendland, "wendland")->Apply(arguments);

}  // namespace

BENCHMARK_MAIN();
