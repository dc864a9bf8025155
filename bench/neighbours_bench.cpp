// Neighbour search benchmarks (STYLE item 11): the list build and the pair loop are timed
// separately, with particles in random order and sorted by cell.
//
//   build/<backend>/<distribution>/<order>/N:<n>/omp_threads:<t>   NeighbourSearch::build
//   pairs/<distribution>/<order>/...           density sum over the CSR list (cubic spline W)
//   pairs_cell_runs/<distribution>/cell_sorted/...   the same sum over linked-cell runs, no list
//
// Distributions: "uniform", a square lattice at spacing dp with h = 1.3 dp; "half_refined", the
// left half at dp and h, the right half at dp/2 and h/2 (as after splitting), same total N.
// Orders: "shuffled" (random), "cell_sorted" (sort_by_cell with the linked-cell grid, as the
// solver keeps the store), "search_sorted" (reordered by the backend's own search_order(); for
// linked cells the same as cell_sorted).
// Counters: time_per_particle (wall time / N; shown in ns) and neighbours_per_particle.
// Run one thread count per process (bench/run_neighbour_targets.sh does): after a parallel region
// with more threads, libgomp's idle pool threads slow down the 1-thread runs.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "sph/kernels/kernels.hpp"
#include "sph/neighbours/linked_cells.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/particles/spatial_sort.hpp"

namespace sph {
namespace {

constexpr double dp = 1e-3;
constexpr double h_over_dp = 1.3;
constexpr double support = CubicSpline::support;

enum class Distribution { uniform, half_refined };
enum class Order { shuffled, cell_sorted, search_sorted };

const char* name_of(Distribution d) { return d == Distribution::uniform ? "uniform" : "half_refined"; }
const char* name_of(Order o) {
  switch (o) {
    case Order::shuffled: return "shuffled";
    case Order::cell_sorted: return "cell_sorted";
    case Order::search_sorted: return "search_sorted";
  }
  return "?";
}

struct Cloud {
  std::vector<double> x, y, h;
  std::size_t size() const { return x.size(); }
  SearchInput input() const { return {x, y, h, support}; }
};

// cols x rows == count with cols / rows as close to `aspect` as the divisors of count allow.
std::pair<std::size_t, std::size_t> lattice_shape(std::size_t count, double aspect) {
  std::size_t best = 1;
  for (std::size_t cols = 1; cols <= count; ++cols)
    if (count % cols == 0 &&
        std::abs(std::log(double(cols * cols) / double(count) / aspect)) <
            std::abs(std::log(double(best * best) / double(count) / aspect)))
      best = cols;
  return {best, count / best};
}

void add_lattice(Cloud& c, std::size_t cols, std::size_t rows, double spacing, double x0) {
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < cols; ++i) {
      c.x.push_back(x0 + (double(i) + 0.5) * spacing);
      c.y.push_back((double(j) + 0.5) * spacing);
      c.h.push_back(h_over_dp * spacing);
    }
}

Cloud generate(Distribution d, std::size_t n) {
  Cloud c;
  if (d == Distribution::uniform) {
    const auto [cols, rows] = lattice_shape(n, 1.0);
    add_lattice(c, cols, rows, dp, 0.0);
  } else {
    // n/5 coarse particles on the left half and 4n/5 fine ones on the right: a square domain of
    // width 2 * cols * dp and height rows * dp.
    const auto [cols, rows] = lattice_shape(n / 5, 0.5);
    add_lattice(c, cols, rows, dp, 0.0);
    add_lattice(c, 2 * cols, 2 * rows, dp / 2, double(cols) * dp);
  }
  return c;
}

Cloud permuted(const Cloud& c, std::span<const std::uint32_t> order) {
  Cloud p;
  for (const std::uint32_t k : order) {
    p.x.push_back(c.x[k]);
    p.y.push_back(c.y[k]);
    p.h.push_back(c.h[k]);
  }
  return p;
}

Cloud arranged(const Cloud& c, Order order, NeighbourBackend backend) {
  if (order == Order::shuffled) {
    std::vector<std::uint32_t> perm(c.size());
    std::iota(perm.begin(), perm.end(), 0u);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(42));
    return permuted(c, perm);
  }
  if (order == Order::search_sorted) {
    const auto search = make_neighbour_search(backend);
    NeighbourList list;
    search->build(c.input(), list);
    return permuted(c, search->search_order());
  }
  ParticleStore store;
  std::vector<Particle> particles(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    particles[k].x = c.x[k];
    particles[k].y = c.y[k];
    particles[k].h = c.h[k];
  }
  store.add(particles);
  CellGrid grid;
  sort_by_cell(store, support * *std::max_element(c.h.begin(), c.h.end()), grid);
  return {store.x, store.y, store.h};
}

// Clouds are cached: a repetition re-runs the benchmark function, setup included.
const Cloud& cloud(Distribution d, Order order, std::size_t n,
                   NeighbourBackend backend = NeighbourBackend::linked_cells) {
  static std::map<std::tuple<Distribution, Order, std::size_t, NeighbourBackend>, Cloud> cache;
  if (order != Order::search_sorted) backend = NeighbourBackend::linked_cells;  // one copy will do
  auto [it, inserted] = cache.try_emplace({d, order, n, backend});
  if (inserted) it->second = arranged(generate(d, n), order, backend);
  return it->second;
}

void set_counters(benchmark::State& state, std::size_t n, std::size_t pairs) {
  // The inverse of a rate of n particles per iteration: seconds per particle.
  state.counters["time_per_particle"] = benchmark::Counter(
      double(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["neighbours_per_particle"] = double(pairs) / double(std::max<std::size_t>(n, 1));
  state.counters["N"] = double(n);
}

void bench_build(benchmark::State& state, NeighbourBackend backend, Distribution d, Order order) {
  omp_set_num_threads(int(state.range(1)));
  const Cloud& c = cloud(d, order, std::size_t(state.range(0)), backend);
  const auto search = make_neighbour_search(backend);
  NeighbourList list;
  search->build(c.input(), list);  // reach steady-state capacities before timing
  for (auto _ : state) {
    search->build(c.input(), list);
    benchmark::DoNotOptimize(list.indices.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, c.size(), list.pair_count());
}

double density_term(const CubicSpline& kernel, double dx, double dy, double h_i, double h_j) {
  return kernel.W(std::sqrt(dx * dx + dy * dy), 0.5 * (h_i + h_j));
}

void bench_pairs(benchmark::State& state, Distribution d, Order order) {
  omp_set_num_threads(int(state.range(1)));
  const Cloud& c = cloud(d, order, std::size_t(state.range(0)));
  NeighbourList list;
  LinkedCellSearch().build(c.input(), list);
  const CubicSpline kernel;
  const std::size_t n = c.size();
  std::vector<double> rho(n);
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0.0;
      for (std::uint32_t j : list.of(i)) sum += density_term(kernel, c.x[i] - c.x[j], c.y[i] - c.y[j], c.h[i], c.h[j]);
      rho[i] = sum;
    }
    benchmark::DoNotOptimize(rho.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, n, list.pair_count());
}

// The alternative to storing a list (DESIGN, performance notes): on a cell-sorted store, sum over
// the three runs of cells around each particle's cell and test the cutoff in the loop.
void bench_pairs_cell_runs(benchmark::State& state, Distribution d) {
  omp_set_num_threads(int(state.range(1)));
  const Cloud& c = cloud(d, Order::cell_sorted, std::size_t(state.range(0)));
  const std::size_t n = c.size();
  CellGrid grid;
  grid.build(c.x, c.y, support * *std::max_element(c.h.begin(), c.h.end()));
  const auto order = grid.order();
  const auto cell_start = grid.cell_start();
  const auto cell_of = grid.cell_of();
  const std::size_t nx = grid.nx(), ny = grid.ny();
  const CubicSpline kernel;
  std::vector<double> rho(n);
  std::size_t pairs = 0;
  for (auto _ : state) {
    pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : pairs)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t cx = cell_of[i] % nx, cy = cell_of[i] / nx;
      const std::size_t x_lo = cx > 0 ? cx - 1 : 0, x_hi = std::min(cx + 1, nx - 1);
      const std::size_t y_lo = cy > 0 ? cy - 1 : 0, y_hi = std::min(cy + 1, ny - 1);
      double sum = 0.0;
      for (std::size_t row = y_lo; row <= y_hi; ++row)
        for (std::size_t k = cell_start[row * nx + x_lo]; k < cell_start[row * nx + x_hi + 1]; ++k) {
          const std::uint32_t j = order[k];
          const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j];
          if (j != i && within_support(dx, dy, c.h[i], c.h[j], support)) {
            sum += density_term(kernel, dx, dy, c.h[i], c.h[j]);
            ++pairs;
          }
        }
      rho[i] = sum;
    }
    benchmark::DoNotOptimize(rho.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, n, pairs);
}

void sizes_and_threads(benchmark::internal::Benchmark* b) {
  b->ArgNames({"N", "omp_threads"});
  for (std::int64_t n : {1'000, 10'000, 100'000, 1'000'000})
    for (std::int64_t threads : {1, 2}) b->Args({n, threads});
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

void register_all() {
  for (Distribution d : {Distribution::uniform, Distribution::half_refined}) {
    for (Order order : {Order::shuffled, Order::cell_sorted, Order::search_sorted})
      for (NeighbourBackend backend : {NeighbourBackend::linked_cells, NeighbourBackend::quadtree}) {
        const std::string name = std::string("build/") + std::string(to_string(backend)) + "/" +
                                 name_of(d) + "/" + name_of(order);
        benchmark::RegisterBenchmark(name.c_str(), bench_build, backend, d, order)->Apply(sizes_and_threads);
      }
    for (Order order : {Order::shuffled, Order::cell_sorted}) {
      const std::string name = std::string("pairs/") + name_of(d) + "/" + name_of(order);
      benchmark::RegisterBenchmark(name.c_str(), bench_pairs, d, order)->Apply(sizes_and_threads);
    }
    const std::string name = std::string("pairs_cell_runs/") + name_of(d) + "/cell_sorted";
    benchmark::RegisterBenchmark(name.c_str(), bench_pairs_cell_runs, d)->Apply(sizes_and_threads);
  }
}

}  // namespace
}  // namespace sph

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  sph::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
