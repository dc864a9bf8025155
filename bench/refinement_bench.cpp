// The split stage alone: a square lattice of N particles (10^5, 10^6) with the optional fields a
// Verlet run with viscosity carries, 10 % of them in a refinement zone (a band across the lattice),
// split once; 1 and 2 threads. The store is restored between iterations (not timed).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

#include "sph/neighbours/linked_cells.hpp"
#include "sph/refinement/refinement.hpp"

namespace {

void BM_Split(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto side = static_cast<std::size_t>(std::sqrt(double(n)));
  const double dp = 1e-3;
  std::vector<sph::Particle> particles;
  for (std::size_t j = 0; j < side; ++j)
    for (std::size_t i = 0; i < side; ++i)
      particles.push_back({(double(i) + 0.5) * dp, (double(j) + 0.5) * dp, 0.1, 0.0, 1000.0, 0.0, 1000.0 * dp * dp, 1.3 * dp});
  sph::ParticleStore initial;
  initial.add(particles);
  for (const auto f : {sph::OptionalField::acceleration, sph::OptionalField::density_rate, sph::OptionalField::strain_rate})
    initial.enable(f);
  sph::NeighbourList list;
  sph::LinkedCellSearch().build({initial.x, initial.y, initial.h, 3.0}, list);
  sph::RefinementOptions options;
  const double width = double(side) * dp;
  options.zones.push_back(sph::Rectangle{0.45 * width, 0.0, 0.55 * width, width});  // 10 %
  sph::Refinement refinement(options, sph::Gaussian{}, 1000.0, {}, [](double, double) { return true; });
  sph::ParticleStore store;
  std::size_t split = 0;
  for (auto _ : state) {
    state.PauseTiming();
    store = initial;
    state.ResumeTiming();
    split = refinement.split(store, list);
  }
  state.counters["split"] = double(split);
  state.counters["time_per_split"] =
      benchmark::Counter(double(split) * double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_Split)
    ->ArgsProduct({{100000, 1000000}, {1, 2}})
    ->ArgNames({"N", "omp_threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
