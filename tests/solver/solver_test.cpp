// Whole-solver tests: conservation, a hydrostatic column at rest, backend independence, and the
// assembled pipeline holding exactly the enabled passes.
#include "sph/solver/solver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/scene.hpp"
#include "support/allocation_counter.hpp"

namespace sph {
namespace {

// A tank of width W holding water of depth H at rest (hydrostatic initial state).
std::string hydrostatic_scene(double dp, const std::string& extra = "") {
  return R"(
name: hydrostatic
parameters:
  H: 0.4
  W: 0.2
  g: 9.81
dp: )" + std::to_string(dp) + R"(
kernel: gaussian
integrator: verlet
c0: 20*sqrt(g*H)
viscosity: 1.0e-3
gravity: [0, -g]
fluid:
  - rectangle: [0, 0, W, H]
walls:
  - tank: [0, 0, W, 1.5*H]
    layers: 3
)" + extra;
}

struct Totals {
  double mass = 0, px = 0, py = 0;
};
Totals totals(const ParticleStore& s) {
  Totals t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    t.mass += s.m[i];
    t.px += s.m[i] * s.vx[i];
    t.py += s.m[i] * s.vy[i];
  }
  return t;
}

// A free blob of fluid (no walls, no gravity, 0.3 x 0.2 m at dp = 0.01) with random velocities,
// its particles moved off the lattice, so that the pair sums do not cancel by symmetry.
BuiltScene random_blob(const std::vector<std::string>& sets = {}) {
  const double dp = 0.01;
  Scene scene = parse_scene(R"(
dp: 0.01
kernel: cubic
c0: 20
viscosity: 1.0e-2
artificial_viscosity: 0.1
gravity: [0, 0]
fluid:
  - rectangle: [0, 0, 0.3, 0.2]
    pressure: zero
)", "blob", sets);
  BuiltScene built = build_scene(scene);
  ParticleStore& s = built.particles;
  std::mt19937 rng(1);
  std::normal_distribution<double> u(0.0, 0.5);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = u(rng);
    s.vy[i] = u(rng);
    s.x[i] += 0.1 * dp * u(rng);
  }
  return built;
}

// The random blob: every pair force of (16), the artificial viscosity included, is antisymmetric,
// so total momentum is conserved to round-off; mass is carried by the particles and exactly
// conserved.
TEST(Solver, ConservesMassAndMomentumToRoundOff) {
  BuiltScene built = random_blob();
  ParticleStore& s = built.particles;
  const Totals before = totals(s);
  Solver solver(s, built.solver);
  for (int k = 0; k < 500; ++k) solver.step();
  const Totals after = totals(s);
  const double momentum_scale = before.mass * 0.5;  // total mass x typical speed
  EXPECT_EQ(after.mass, before.mass);
  EXPECT_NEAR(after.px, before.px, 1e-12 * momentum_scale);
  EXPECT_NEAR(after.py, before.py, 1e-12 * momentum_scale);
}

// The time-bins tests run each integrator in bins (binned_leapfrog.cpp, binned_verlet.cpp).
class TimeBinsSolverTest : public ::testing::TestWithParam<IntegratorKind> {
 protected:
  std::string integrator() const { return "integrator=" + std::string(to_string(GetParam())); }
};

INSTANTIATE_TEST_SUITE_P(BothSchemes, TimeBinsSolverTest,
                         ::testing::Values(IntegratorKind::leapfrog, IntegratorKind::verlet),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// The same blob with its left half refined, without and with time bins. Without them every pair's
// two forces are evaluated together and momentum is conserved to round-off; with them a pair
// across two bins is evaluated at the two particles' own times, and momentum drifts. The drift is
// printed (docs/reports/refinement.md#local-time-stepping) and held below 1 % of the momentum
// scale.
TEST_P(TimeBinsSolverTest, TimeBinsConserveMassAndDriftInMomentum) {
  double drift[2] = {0.0, 0.0};
  for (const bool bins : {false, true}) {
    std::vector<std::string> sets = {integrator(), "refinement.zones=[{rectangle: [0, 0, 0.15, 0.2]}]",
                                     "refinement.transition=4"};
    if (bins) sets.push_back("time_bins=on");
    BuiltScene built = random_blob(sets);
    ParticleStore& s = built.particles;
    Solver solver(s, built.solver);  // splits the zone: the totals are of the refined blob
    const Totals before = totals(s);
    for (int k = 0; k < 300; ++k) solver.step();
    const Totals after = totals(s);
    const double momentum_scale = before.mass * 0.5;
    EXPECT_NEAR(after.mass, before.mass, 1e-14 * before.mass);  // particles split on the way: summed in another order
    if (bins) {
      EXPECT_GT(solver.sub_steps(), solver.steps()) << "two bins or more were used";
    }
    drift[bins] = std::hypot(after.px - before.px, after.py - before.py) / momentum_scale;
  }
  std::printf("%s: momentum drift over 300 steps / (mass x 0.5 m/s): %.2e without bins, %.2e with\n",
              std::string(to_string(GetParam())).c_str(), drift[0], drift[1]);
  EXPECT_LT(drift[0], 1e-12);
  EXPECT_LT(drift[1], 1e-2);
}

// A plane sound wave (u = u0 sin(k x), p = rho0 c0 u: it travels to +x) along a periodic channel
// 1 m long, 50 particles to the wavelength, no viscosity to speak of.
constexpr std::string_view sound_wave_scene = R"(
name: sound_wave
parameters:
  L: 1.0
  c: 10.0
  u0: 0.01
  p_b: 0
dp: L/50
kernel: wendland
integrator: leapfrog
rho0: 1000
c0: c
viscosity: 1.0e-6
gravity: [0, 0]
fluid:
  - rectangle: [0, 0, L, L/5]
    velocity: [u0*sin(2*pi*x/L), 0]
    pressure: p_b + 1000*c*u0*sin(2*pi*x/L)
domain:
  box: [0, 0, L, L/5]
  periodic: xy
)";

// The channel's right half split once: its particles' own steps are half the left's.
const std::vector<std::string> right_half_split = {"refinement.zones=[{rectangle: [L/2, 0, L, L/5]}]", "refinement.transition=4"};

std::vector<std::string> with_bins(std::vector<std::string> sets) {
  sets.push_back("time_bins=on");
  return sets;
}

// The wave's amplitude: the velocity's Fourier mode k = 2 pi / L over the fluid, by volume.
double wave_amplitude(const ParticleStore& s) {
  constexpr double length = 1.0, area = 0.2;
  const double k = 2.0 * std::acos(-1.0) / length;
  double re = 0.0, im = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double volume = s.m[i] / s.rho[i];
    re += volume * s.vx[i] * std::cos(k * s.x[i]);
    im += volume * s.vx[i] * std::sin(k * s.x[i]);
  }
  return 2.0 * std::hypot(re, im) / area;
}

// The amplitude every 0.025 s to 0.2 s (two periods).
std::vector<double> sound_wave_amplitudes(const std::vector<std::string>& sets, std::size_t& steps, std::size_t& sub_steps) {
  BuiltScene built = build_scene(parse_scene(std::string(sound_wave_scene), "sound_wave", sets));
  Solver solver(built.particles, built.solver);
  std::vector<double> amplitudes;
  for (int sample = 1; sample <= 8; ++sample) {
    const double t = 0.025 * sample;
    while (solver.time() < t - 1e-12) solver.step(t - solver.time());
    amplitudes.push_back(wave_amplitude(built.particles));
  }
  steps = solver.steps();
  sub_steps = solver.sub_steps();
  return amplitudes;
}

// The wave crosses a boundary between time bins four times in two periods: with the channel's
// right half split and bins on, the split particles take two sub-steps to the others' one. The
// refinement's edges move the amplitude by up to 1.5 % (the jump in resolution: without bins as
// with them); the bins add at most 0.1 % of u0 to that (measured: 2.2e-4 under leapfrog, 4.3e-5 under Verlet). Unrefined, the wave
// keeps its amplitude within 0.2 % over the two periods.
TEST_P(TimeBinsSolverTest, ASoundWaveCrossingTimeBinsKeepsItsAmplitude) {
  constexpr double u0 = 0.01;
  std::size_t steps = 0, sub_steps = 0;
  std::vector<std::string> split = right_half_split;
  split.push_back(integrator());
  for (const double a : sound_wave_amplitudes({integrator()}, steps, sub_steps)) EXPECT_NEAR(a, u0, 2e-3 * u0);
  const std::vector<double> without = sound_wave_amplitudes(split, steps, sub_steps);
  const std::vector<double> with = sound_wave_amplitudes(with_bins(split), steps, sub_steps);
  EXPECT_GE(sub_steps, 2 * steps - steps / 10) << "the split half did not take two sub-steps a coarse step";
  for (std::size_t k = 0; k < with.size(); ++k) {
    std::printf("%s, t = %.3f s: amplitude / u0 %.6f without bins, %.6f with\n", std::string(to_string(GetParam())).c_str(),
                0.025 * double(k + 1), without[k] / u0, with[k] / u0);
    EXPECT_NEAR(with[k], without[k], 1e-3 * u0) << "at t = " << 0.025 * double(k + 1) << " s";
  }
}

// The largest speed of the channel's fluid at rest under a background pressure of 1 % of
// rho0 c0^2 (the pressure term is then felt), over 0.2 s.
double peak_speed_at_rest(std::vector<std::string> sets) {
  sets.insert(sets.end(), {"parameters.u0=0", "parameters.p_b=1000"});
  BuiltScene built = build_scene(parse_scene(std::string(sound_wave_scene), "sound_wave", sets));
  const ParticleStore& s = built.particles;
  Solver solver(built.particles, built.solver);
  double peak = 0.0;
  while (solver.time() < 0.2) {
    solver.step(0.2 - solver.time());
    for (std::size_t i = 0; i < s.size(); ++i) peak = std::max(peak, std::hypot(s.vx[i], s.vy[i]));
  }
  return peak;
}

// A lattice at rest: unrefined (one bin) it stays at rest to round-off; with its right half split
// (two bins), the jump in resolution drives a current (1.5e-3 c0: the zone edge of
// docs/reports/refinement.md), and the bins leave it as it is without them (measured: the same
// peak to 5 digits).
TEST_P(TimeBinsSolverTest, ALatticeAtRestInTwoTimeBinsMovesNoMoreThanWithout) {
  EXPECT_LT(peak_speed_at_rest({"time_bins=on", integrator()}), 1e-12);
  std::vector<std::string> split = right_half_split;
  split.push_back(integrator());
  const double without = peak_speed_at_rest(split), with = peak_speed_at_rest(with_bins(split));
  std::printf("%s: peak speed at rest, split half: %.6e m/s without bins, %.6e with\n",
              std::string(to_string(GetParam())).c_str(), without, with);
  EXPECT_LT(with, 1.02 * without);
}

// Water at rest in a tank stays at rest: after 1 s (about 12 acoustic crossings of the depth)
// the mean pressure of the bottom row of fluid is within 5% of rho g (H - dp/2), and the largest
// speed is below 2% of sqrt(g H). Measured at this resolution: see the printed values.
TEST(Solver, HydrostaticColumnStaysAtRest) {
  const double dp = 0.02, H = 0.4, g = 9.81, rho0 = 1000.0;
  Scene scene = parse_scene(hydrostatic_scene(dp), "hydrostatic");
  BuiltScene built = build_scene(scene);
  ParticleStore& s = built.particles;
  Solver solver(s, built.solver);
  while (solver.time() < 1.0) solver.step(1.0 - solver.time());
  double bottom_p = 0.0, max_speed = 0.0;
  int bottom = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    max_speed = std::max(max_speed, std::hypot(s.vx[i], s.vy[i]));
    if (s.y[i] < dp) {
      bottom_p += s.p[i];
      ++bottom;
    }
  }
  ASSERT_GT(bottom, 0);
  bottom_p /= bottom;
  const double expected = rho0 * g * (H - 0.5 * dp);
  std::printf("hydrostatic: bottom pressure %.1f Pa (expected %.1f, %+.2f%%), max speed %.4f m/s = %.3f%% sqrt(gH)\n",
              bottom_p, expected, 100.0 * (bottom_p / expected - 1.0), max_speed, 100.0 * max_speed / std::sqrt(g * H));
  EXPECT_NEAR(bottom_p, expected, 0.05 * expected);
  EXPECT_LT(max_speed, 0.02 * std::sqrt(g * H));
}

// Neighbour lists are sorted by index, so both backends feed the passes the same pairs in the
// same order: the runs are bitwise identical.
TEST(Solver, LinkedCellsAndQuadtreeGiveBitwiseTheSameRun) {
  Scene a = parse_scene(hydrostatic_scene(0.02), "hydrostatic", {"neighbour_search=linked_cells"});
  Scene b = parse_scene(hydrostatic_scene(0.02), "hydrostatic", {"neighbour_search=quadtree"});
  BuiltScene built_a = build_scene(a), built_b = build_scene(b);
  ParticleStore &sa = built_a.particles, &sb = built_b.particles;
  // Stir it so that the flow is not trivial.
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (sa.kind[i] == ParticleKind::fluid) sa.vx[i] = sb.vx[i] = 0.3 * std::sin(17.0 * sa.y[i]);
  Solver solver_a(sa, built_a.solver), solver_b(sb, built_b.solver);
  for (int k = 0; k < 300; ++k) {
    solver_a.step();
    solver_b.step();
  }
  EXPECT_EQ(solver_a.time(), solver_b.time());
  EXPECT_TRUE(sa.x == sb.x && sa.y == sb.y && sa.vx == sb.vx && sa.vy == sb.vy && sa.rho == sb.rho);
}

// Every pass gathers into particle i only, in list order, and AKDE's geometric mean is summed in
// index order: the run does not depend on the number of threads, bit for bit, with the default
// terms and with every stability method on. (The dam break has 5138 particles, above the
// threshold for a team.)
const std::vector<std::string> every_method = {
    "artificial_pressure=on",        "repulsion.beta=1",        "repulsion.pairs=all",
    "smoothing_length=akde",         "density_diffusion=on",   "shifting=on",
    "shepard_filter.interval=10",    "artificial_viscosity=0.01"};

TEST(Solver, SameRunOnOneAndTwoThreads) {
  auto run = [](int threads, const std::vector<std::string>& sets) {
    omp_set_num_threads(threads);
    Scene scene = parse_scene(std::string(find_builtin_scene("dam_break")->yaml), "dam_break", sets);
    BuiltScene built = build_scene(scene);
    Solver solver(built.particles, built.solver);
    for (int k = 0; k < 60; ++k) solver.step();
    return built.particles;
  };
  const std::vector<std::string> time_bins = {"time_bins=on", "integrator=leapfrog", "shifting=on",
                                              "refinement.zones=[{rectangle: [0, 0, 0.6, 0.146]}]", "refinement.transition=4"};
  std::vector<std::string> verlet_bins = time_bins;
  verlet_bins[1] = "integrator=verlet";
  for (const auto& sets :
       {std::vector<std::string>{"viscosity=1e-3", "artificial_viscosity=0.01"}, every_method, time_bins, verlet_bins}) {
    const ParticleStore one = run(1, sets), two = run(2, sets);
    EXPECT_TRUE(one.x == two.x && one.y == two.y && one.vx == two.vx && one.vy == two.vy && one.rho == two.rho &&
                one.h == two.h)
        << sets.front() << " " << sets[1];
  }
  omp_set_num_threads(omp_get_num_procs());
}

// The pairs' kernel values recomputed by every pass or stored by the search are the same numbers
// (pair_geometry.hpp): the runs are bitwise identical, with every method on (AKDE's unequal h,
// the kernel ratio of artificial pressure and tensile shifting), on a periodic scene, and for
// each kernel.
TEST(Solver, StoredAndRecomputedPairsGiveBitwiseTheSameRun) {
  auto run = [](std::string_view yaml, std::vector<std::string> sets, const char* pair_data) {
    sets.push_back(std::string("pair_data=") + pair_data);
    Scene scene = parse_scene(std::string(yaml), "scene", sets);
    BuiltScene built = build_scene(scene);
    Solver solver(built.particles, built.solver);
    for (int k = 0; k < 40; ++k) solver.step();
    return built.particles;
  };
  const std::string_view dam_break = find_builtin_scene("dam_break")->yaml, vortex = find_builtin_scene("taylor_green")->yaml;
  std::vector<std::pair<std::string_view, std::vector<std::string>>> cases = {{dam_break, every_method}, {vortex, {}}};
  for (const char* kernel : {"gaussian", "cubic", "liq"}) cases.push_back({dam_break, {std::string("kernel=") + kernel}});
  for (const auto& [yaml, sets] : cases) {
    const ParticleStore recomputed = run(yaml, sets, "recompute"), stored = run(yaml, sets, "store");
    EXPECT_TRUE(recomputed.x == stored.x && recomputed.y == stored.y && recomputed.vx == stored.vx &&
                recomputed.vy == stored.vy && recomputed.rho == stored.rho && recomputed.h == stored.h)
        << (sets.empty() ? "taylor_green" : sets.front());
  }
}

// Lists kept with a skin are the lists of a search every step (skinned_lists.hpp), so the runs
// are bitwise identical: through re-sorts (which renumber the particles), AKDE's growing h and
// pilot lists, splitting, the sub-steps of time bins (which list some particles), and a periodic
// scene; and the skin saves most of the searches.
TEST(Solver, ListsKeptWithASkinGiveBitwiseTheSameRun) {
  auto run = [](std::string_view yaml, std::vector<std::string> sets, const char* skin, std::size_t& searches) {
    sets.push_back(std::string("neighbour_skin=") + skin);
    Scene scene = parse_scene(std::string(yaml), "scene", sets);
    BuiltScene built = build_scene(scene);
    Solver solver(built.particles, built.solver);
    for (int k = 0; k < 70; ++k) solver.step();
    searches = solver.searches();
    return built.particles;
  };
  const std::string_view dam_break = find_builtin_scene("dam_break")->yaml, vortex = find_builtin_scene("taylor_green")->yaml;
  const std::vector<std::pair<std::string_view, std::vector<std::string>>> cases = {
      {dam_break, {}},
      {dam_break, every_method},
      {dam_break, {"resolution=20", "refinement.zones=[{rectangle: [0, 0, 0.146, 0.08]}]", "refinement.merge=on"}},
      {vortex, {}}};
  for (const auto& [yaml, sets] : cases) {
    std::size_t every_step = 0, kept = 0;
    const ParticleStore searched = run(yaml, sets, "0", every_step), skinned = run(yaml, sets, "0.2", kept);
    const std::string name = sets.empty() ? (yaml == vortex ? "taylor_green" : "dam_break") : sets.front();
    EXPECT_TRUE(searched.x == skinned.x && searched.y == skinned.y && searched.vx == skinned.vx &&
                searched.vy == skinned.vy && searched.rho == skinned.rho && searched.h == skinned.h && searched.id == skinned.id)
        << name;
    EXPECT_GE(every_step, 70u) << name;
    EXPECT_LT(kept, every_step) << name;
    if (sets.empty()) {
      EXPECT_LT(3 * kept, every_step) << name;  // fixed h: a list lasts several steps
    }
  }
  // Time bins: the sub-steps filter the coarse step's candidates for the particles they list.
  ParticleStore binned[2];
  for (const int skinned : {0, 1}) {
    BuiltScene built = random_blob({"integrator=leapfrog", "refinement.zones=[{rectangle: [0, 0, 0.15, 0.2]}]",
                                    "refinement.transition=4", "time_bins=on", skinned ? "neighbour_skin=0.2" : "neighbour_skin=0"});
    Solver solver(built.particles, built.solver);
    for (int k = 0; k < 100; ++k) solver.step();
    EXPECT_GT(solver.sub_steps(), solver.steps()) << "two bins or more were used";
    binned[skinned] = built.particles;
  }
  EXPECT_TRUE(binned[0].x == binned[1].x && binned[0].vx == binned[1].vx && binned[0].rho == binned[1].rho) << "time bins";
}

// The step loop allocates nothing once its buffers have grown (the first steps and the first sort
// by cell size them), on a team of two threads, also with every stability method on.
TEST(Solver, StepsAllocateNothingOnceWarm) {
  omp_set_num_threads(2);
  for (const auto& sets : {std::vector<std::string>{"viscosity=1e-3", "artificial_viscosity=0.01"}, every_method}) {
    Scene scene = parse_scene(std::string(find_builtin_scene("dam_break")->yaml), "dam_break", sets);
    BuiltScene built = build_scene(scene);
    Solver solver(built.particles, built.solver);
    for (int k = 0; k < 2 * built.solver.sort_interval + 2; ++k) solver.step();
    const std::size_t before = test_support::heap_allocations();
    for (int k = 0; k < 3 * built.solver.sort_interval; ++k) solver.step();
    EXPECT_EQ(test_support::heap_allocations(), before) << sets.front();
  }
  omp_set_num_threads(omp_get_num_procs());
}

// No pass but summation density reads a pair of two boundary particles (continuity.hpp), so their
// lists hold only their fluid neighbours, and the fluid's lists keep their wall neighbours; with
// summation density, which sums a wall particle's walls too, the lists are whole. Either way j
// is in i's list exactly when i is in j's.
TEST(Solver, WallListsHoldTheirWallNeighboursOnlyWhenTheDensityIsSummed) {
  struct Counts {
    std::size_t wall_wall = 0, wall_fluid = 0, fluid_wall = 0, asymmetric = 0;
  };
  auto count = [](const std::string& yaml, const std::vector<std::string>& sets) {
    Scene scene = parse_scene(yaml, "scene", sets);
    BuiltScene built = build_scene(scene);
    const ParticleStore& s = built.particles;
    Solver solver(built.particles, built.solver);
    solver.step();
    const NeighbourList& list = solver.neighbours();
    Counts c;
    for (std::size_t i = 0; i < list.size(); ++i)
      for (const std::uint32_t j : list.of(i)) {
        const bool wall_i = s.kind[i] != ParticleKind::fluid, wall_j = s.kind[j] != ParticleKind::fluid;
        c.wall_wall += wall_i && wall_j;
        c.wall_fluid += wall_i && !wall_j;
        c.fluid_wall += !wall_i && wall_j;
        const auto back = list.of(j);
        c.asymmetric += std::find(back.begin(), back.end(), static_cast<std::uint32_t>(i)) == back.end();
      }
    return c;
  };
  const Counts continuity = count(hydrostatic_scene(0.02), {});
  EXPECT_EQ(continuity.wall_wall, 0u);
  EXPECT_GT(continuity.wall_fluid, 0u);
  EXPECT_EQ(continuity.wall_fluid, continuity.fluid_wall);
  EXPECT_EQ(continuity.asymmetric, 0u);
  // A channel between two walls, periodic along it: no free surface, so summation is accepted.
  const Counts summation = count(std::string(find_builtin_scene("poiseuille")->yaml), {"density=summation"});
  EXPECT_GT(summation.wall_wall, 0u);
  EXPECT_GT(summation.wall_fluid, 0u);
  EXPECT_EQ(summation.asymmetric, 0u);
}

TEST(Solver, PipelineHoldsOnlyTheEnabledPasses) {
  auto passes = [](const std::string& yaml, const std::vector<std::string>& sets) {
    Scene scene = parse_scene(yaml, "scene", sets);
    BuiltScene built = build_scene(scene);
    return Solver(built.particles, built.solver).pass_names();
  };
  const std::string tank = hydrostatic_scene(0.05), vortex(find_builtin_scene("taylor_green")->yaml);
  using V = std::vector<std::string>;
  EXPECT_EQ(passes(tank, {}), (V{"density: rates(continuity, strain_rate)", "forces: tait_pressure",
                                 "forces: momentum(pressure, newtonian_stress)", "density_rate: rates(continuity)"}));
  EXPECT_EQ(passes(tank, {"viscosity=0"}), (V{"density: rates(continuity)", "forces: tait_pressure",
                                             "forces: momentum(pressure)", "density_rate: rates(continuity)"}));
  EXPECT_EQ(passes(tank, {"viscosity=0", "integrator=leapfrog"}),
            (V{"density: rates(continuity)", "forces: tait_pressure", "forces: momentum(pressure)"}));
  EXPECT_EQ(passes(vortex, {"viscosity=0", "density=summation"}),
            (V{"density: summation_density", "forces: tait_pressure", "forces: momentum(pressure)"}));
  EXPECT_EQ(passes(vortex, {"density=summation", "artificial_viscosity=0.01"}),
            (V{"density: summation_density", "density: rates(strain_rate)", "forces: tait_pressure",
               "forces: momentum(pressure, newtonian_stress, artificial_viscosity)"}));
}

// Density by summation (18) on the dam break: the free surface and the corners have up to half
// their neighbours, (18) would start with density errors of 0.49 and the column would explode; the
// solver refuses it and says why.
TEST(Solver, SummationDensityIsRefusedOnAFreeSurface) {
  Scene scene = parse_scene(std::string(find_builtin_scene("dam_break_paper")->yaml), "dam_break_paper",
                            {"density=summation"});
  BuiltScene built = build_scene(scene);
  try {
    Solver solver(built.particles, built.solver);
    FAIL() << "summation density on a free surface was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("free surface"), std::string::npos) << e.what();
  }
}

// Where every kernel is full (a periodic box), every kernel's sum_j V_j W_ij is within 5% of 1 on
// the lattice, so (18) is accepted for each of them.
TEST(Solver, SummationDensityIsAcceptedWithoutAFreeSurface) {
  for (const std::string_view kernel : kernel_names()) {
    Scene scene = parse_scene(std::string(find_builtin_scene("taylor_green")->yaml), "taylor_green",
                              {"density=summation", "kernel=" + std::string(kernel)});
    BuiltScene built = build_scene(scene);
    EXPECT_NO_THROW(Solver(built.particles, built.solver)) << kernel;
  }
}

// A wall particle whose neighbours move away keeps rho0 (never sucks fluid in).
TEST(Solver, WallDensityNeverDropsBelowRho0) {
  Scene scene = parse_scene(hydrostatic_scene(0.02), "hydrostatic", {"gravity=[0, 9.81]"});  // fluid falls up
  BuiltScene built = build_scene(scene);
  ParticleStore& s = built.particles;
  Solver solver(s, built.solver);
  for (int k = 0; k < 200; ++k) solver.step();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == ParticleKind::wall) {
      ASSERT_GE(s.rho[i], 1000.0) << "wall particle " << s.id[i];
    }
}

TEST(Solver, NonFiniteStateStopsWithDiagnosis) {
  Scene scene = parse_scene(hydrostatic_scene(0.05), "hydrostatic");
  BuiltScene built = build_scene(scene);
  ParticleStore& s = built.particles;
  Solver solver(s, built.solver);
  s.rho[3] = std::nan("");  // as a broken equation of state would leave it
  try {
    solver.step();
    FAIL() << "a NaN velocity went unnoticed";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

// Beside the tank a particle went through a wall; above the walls' top it was thrown over them.
TEST(Solver, FluidLeavingTheDomainStopsWithDiagnosis) {
  auto diagnosis = [](double x, double y) {
    Scene scene = parse_scene(hydrostatic_scene(0.05), "hydrostatic");
    BuiltScene built = build_scene(scene);
    ParticleStore& s = built.particles;
    Solver solver(s, built.solver);
    s.x[0] = x;  // a fluid particle outside the tank
    s.y[0] = y;
    try {
      solver.step();
    } catch (const SimulationError& e) {
      EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos) << e.what();
      return std::string(e.what());
    }
    ADD_FAILURE() << "an escaped particle went unnoticed";
    return std::string();
  };
  EXPECT_NE(diagnosis(5.0, 0.5).find("escaped through a wall"), std::string::npos);
  EXPECT_NE(diagnosis(5.0, 100.0).find("thrown over the walls"), std::string::npos);
}

// domain.escaped: remove takes out whatever left the box; remove_splashes only what went over the
// walls' top (sideways above it), and through a wall the run still stops.
TEST(Solver, EscapedFluidIsRemovedAsTheSceneSays) {
  const auto after_a_step = [](const std::string& policy, double x, double y) {
    Scene scene = parse_scene(hydrostatic_scene(0.05, "domain: {escaped: " + policy + "}\n"), "hydrostatic");
    BuiltScene built = build_scene(scene);
    ParticleStore& s = built.particles;
    Solver solver(s, built.solver);
    const std::size_t fluid = s.count(ParticleKind::fluid);
    const double mass = s.m[0];
    s.x[0] = x;
    s.y[0] = y;
    try {
      solver.step();
    } catch (const SimulationError& e) {
      return std::string(e.what());
    }
    EXPECT_EQ(s.count(ParticleKind::fluid), fluid - solver.removed_escaped());
    EXPECT_EQ(solver.escaped_mass(), static_cast<double>(solver.removed_escaped()) * mass);
    return std::string("removed ") + std::to_string(solver.removed_escaped());
  };
  const double walls_top = 0.6 - 0.025;  // the highest wall particle: the tank's 1.5 H, open above, less dp / 2
  EXPECT_EQ(after_a_step("remove", 5.0, 0.5), "removed 1");
  EXPECT_EQ(after_a_step("remove", 5.0, 100.0), "removed 1");
  EXPECT_EQ(after_a_step("remove_splashes", -1.0, walls_top + 0.01), "removed 1");
  EXPECT_EQ(after_a_step("remove_splashes", 5.0, 100.0), "removed 1");
  EXPECT_NE(after_a_step("remove_splashes", 5.0, walls_top - 0.01).find("escaped through a wall"), std::string::npos);
  EXPECT_NE(after_a_step("remove_splashes", 0.1, -1.0).find("escaped through a wall"), std::string::npos);
  EXPECT_NE(after_a_step("stop", -1.0, walls_top + 0.01).find("thrown over the walls (above their top, y = 0.575"), std::string::npos);
}

// start_damping's drag on a flow no force acts on (uniform, periodic, pressure zero): the velocity
// is U exp(-t / time_scale) until `until`, then holds, under either integrator and in time bins.
TEST(Solver, StartDampingSlowsTheFluidByItsTimeScaleUntilItsEnd) {
  for (const std::vector<std::string>& scheme : std::vector<std::vector<std::string>>{
           {"integrator=verlet"}, {"integrator=leapfrog"}, {"integrator=leapfrog", "time_bins=on"}}) {
    std::vector<std::string> sets = {"fluid=[{rectangle: [0, 0, L, L], velocity: [U, 0]}]", "resolution=20",
                                     "start_damping={until: 0.05, time_scale: 0.02}"};
    sets.insert(sets.end(), scheme.begin(), scheme.end());
    Scene scene = parse_scene(std::string(find_builtin_scene("taylor_green")->yaml), "taylor_green", sets);
    BuiltScene built = build_scene(scene);
    ParticleStore& s = built.particles;
    Solver solver(s, built.solver);
    double damped_until = 0.0;  // the time of the last damped step's end
    while (solver.time() < 0.1) {
      const double t0 = solver.time();
      solver.step(0.1 - t0);
      if (t0 < 0.05) damped_until = solver.time();
      const double expected = std::exp(-damped_until / 0.02);  // U = 1 m/s
      for (std::size_t i = 0; i < s.size(); ++i) {
        ASSERT_NEAR(s.vx[i], expected, 1e-12) << scheme.back() << ": particle " << i << " at t = " << solver.time();
        ASSERT_NEAR(s.vy[i], 0.0, 1e-12) << scheme.back();
      }
    }
    EXPECT_GT(damped_until, 0.05);  // the step that crossed `until` was damped, none after it
  }
}

}  // namespace
}  // namespace sph
