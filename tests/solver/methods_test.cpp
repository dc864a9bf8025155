// The stability methods in the assembled solver: at zero strength each gives bitwise the run
// without it; the variable-h forms give the h they predict; shifting and density diffusion on a
// tank at rest; the artificial pressure turns a tensile pair's attraction into repulsion.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/scene.hpp"
#include "sph/solver/solver.hpp"

namespace sph {
namespace {

// The paper's dam break: no method switched on, so each one tested here is the only one.
ParticleStore run_dam_break(const std::vector<std::string>& sets, int steps) {
  Scene scene = parse_scene(std::string(find_builtin_scene("dam_break_paper")->yaml), "dam_break_paper", sets);
  BuiltScene built = build_scene(scene);
  Solver solver(built.particles, built.solver);
  for (int k = 0; k < steps; ++k) solver.step();
  return std::move(built.particles);
}

bool same_state(const ParticleStore& a, const ParticleStore& b) {
  return a.x == b.x && a.y == b.y && a.vx == b.vx && a.vy == b.vy && a.rho == b.rho && a.h == b.h;
}

// The method is in the pipeline (its pass runs), and adds exactly nothing.
TEST(Methods, AtZeroStrengthEachGivesBitwiseTheRunWithout) {
  const int steps = 40;
  const ParticleStore plain = run_dam_break({}, steps);
  const std::vector<std::vector<std::string>> zero = {
      {"artificial_pressure.eps=0", "artificial_pressure.eps_positive=0"},
      {"repulsion.beta=0"},
      {"repulsion.beta=0", "repulsion.pairs=all"},
      {"density_diffusion.form=molteni", "density_diffusion.delta=0"},
      {"density_diffusion.form=fourtakas", "density_diffusion.delta=0"},
      {"shifting.A=0"},
      {"smoothing_length.form=akde", "smoothing_length.k=1", "smoothing_length.eps=0"},
  };
  for (const auto& sets : zero) {
    const ParticleStore with = run_dam_break(sets, steps);
    EXPECT_TRUE(same_state(with, plain)) << sets.front();
  }
  // And at a real strength each does change the run (the comparison above can fail).
  EXPECT_FALSE(same_state(run_dam_break({"artificial_pressure=on"}, steps), plain));
  EXPECT_FALSE(same_state(run_dam_break({"density_diffusion=on"}, steps), plain));
  EXPECT_FALSE(same_state(run_dam_break({"smoothing_length=akde"}, steps), plain));
}

// A periodic square lattice of n x n particles at spacing `spacing`, each with the mass of a dp x dp
// cell at rho0 (so spacing < dp is a uniform compression by (dp / spacing)^2), at rest.
struct PeriodicLattice {
  static constexpr double dp = 0.01, rho0 = 1000.0;
  ParticleStore store;
  SolverOptions options;
  PeriodicLattice(double spacing, SmoothingLengthOptions h, DensityForm density, int n = 24) {
    std::vector<Particle> ps;
    const double rho = rho0 * (dp / spacing) * (dp / spacing);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        ps.push_back(Particle{(i + 0.5) * spacing, (j + 0.5) * spacing, 0.0, 0.0, rho, 0.0, rho0 * dp * dp, 1.3 * dp});
    store.add(ps);
    options.kernel = CubicSpline{};
    options.density = density;
    options.eos = {rho0, 20.0, 7.0, 0.0};
    options.mu = 0.0;
    options.gravity_y = 0.0;
    options.smoothing_length = h;
    options.domain = {0.0, n * spacing, 0.0, n * spacing, true, true};
  }
};

// (24) and (25) on a lattice compressed to 0.9 dp, with the density by summation (18): h follows
// the spacing, 0.9 h0, within the summation's lattice error (1e-3 here).
TEST(Methods, VariableSmoothingLengthFollowsAUniformCompression) {
  for (const SmoothingLengthForm form : {SmoothingLengthForm::density, SmoothingLengthForm::mass}) {
    SmoothingLengthOptions h;
    h.form = form;
    h.K = 1.3;  // (25) with the K that gives h0 at rest on a square lattice
    PeriodicLattice lattice(0.9 * PeriodicLattice::dp, h, DensityForm::summation);
    Solver solver(lattice.store, lattice.options);
    for (int k = 0; k < 3; ++k) solver.step();
    for (std::size_t i = 0; i < lattice.store.size(); ++i)
      ASSERT_NEAR(lattice.store.h[i], 0.9 * 1.3 * PeriodicLattice::dp, 1e-3 * 1.3 * PeriodicLattice::dp) << to_string(form);
  }
}

// AKDE (27) on a uniform distribution: every pilot density equals their geometric mean, so
// lambda = k and h = k h0 for every particle, to round-off.
TEST(Methods, AdaptiveKernelDensityEstimateIsKOnAUniformLattice) {
  SmoothingLengthOptions h;
  h.form = SmoothingLengthForm::akde;
  h.k = 1.2;
  h.eps = 0.5;
  PeriodicLattice lattice(PeriodicLattice::dp, h, DensityForm::continuity);
  Solver solver(lattice.store, lattice.options);
  for (std::size_t i = 0; i < lattice.store.size(); ++i)
    ASSERT_NEAR(lattice.store.h[i], 1.2 * 1.3 * PeriodicLattice::dp, 1e-12);
}

// Water at rest in a tank (the solver tests' tank, dp = 0.02, 1 s), with and without a method:
// the largest speed, and the mean pressure error of the fluid against rho0 g (H - y) over the
// last half second, in units of rho0 g H.
struct TankAtRest {
  double max_speed = 0.0, pressure_error = 0.0, energy_change = 0.0;
};
TankAtRest tank_at_rest(const std::vector<std::string>& sets) {
  const std::string yaml = R"(
parameters:
  H: 0.4
  W: 0.2
  g: 9.81
dp: 0.02
kernel: gaussian
c0: 20*sqrt(g*H)
gravity: [0, -g]
fluid:
  - rectangle: [0, 0, W, H]
walls:
  - tank: [0, 0, W, 1.5*H]
)";
  BuiltScene built = build_scene(parse_scene(yaml, "tank", sets));
  ParticleStore& s = built.particles;
  Solver solver(s, built.solver);
  const double H = 0.4, g = 9.81, rho0 = 1000.0;
  auto energy = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == ParticleKind::fluid) e += s.m[i] * (g * s.y[i] + 0.5 * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]));
    return e;
  };
  const double e0 = energy();
  TankAtRest result;
  int samples = 0;
  for (double t = 0.05; t <= 1.0 + 1e-9; t += 0.05) {
    while (solver.time() < t - 1e-12) solver.step(t - solver.time());
    double err2 = 0.0;
    int fluid = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != ParticleKind::fluid) continue;
      result.max_speed = std::max(result.max_speed, std::hypot(s.vx[i], s.vy[i]) / std::sqrt(g * H));
      const double e = (s.p[i] - rho0 * g * std::max(H - s.y[i], 0.0)) / (rho0 * g * H);
      err2 += e * e;
      ++fluid;
    }
    if (t > 0.5) {
      result.pressure_error += std::sqrt(err2 / fluid);
      ++samples;
    }
  }
  result.pressure_error /= samples;
  result.energy_change = (energy() - e0) / (rho0 * g * H * H * 0.2 / 2.0);
  return result;
}

// Shifting in a tank at rest: the particles move no faster than without it (within 10 %) and the
// pressure stays hydrostatic within 5 % of rho0 g H. (It adds a little pressure noise: in a tank
// with no dissipation the shift moves particles without changing their volumes; the printed
// numbers say how much at this resolution.)
TEST(Methods, ShiftingKeepsATankAtRestStill) {
  const TankAtRest plain = tank_at_rest({}), shifted = tank_at_rest({"shifting=on"});
  std::printf("tank at rest, 1 s: max speed %.4f / %.4f sqrt(gH), pressure error %.4f / %.4f rho0 g H (without / with shifting)\n",
              plain.max_speed, shifted.max_speed, plain.pressure_error, shifted.pressure_error);
  EXPECT_LT(shifted.max_speed, 1.1 * plain.max_speed);
  EXPECT_LT(shifted.pressure_error, 0.05);
}

// Density diffusion in a tank at rest: Molteni & Colagrossi's term diffuses the hydrostatic
// density gradient itself, so the column sinks (it loses potential energy) and its pressure drifts;
// Fourtakas et al.'s correction subtracts the hydrostatic part and keeps it still.
TEST(Methods, HydrostaticCorrectionKeepsStillWaterStill) {
  const TankAtRest molteni = tank_at_rest({"density_diffusion.form=molteni"});
  const TankAtRest fourtakas = tank_at_rest({"density_diffusion.form=fourtakas"});
  std::printf("tank at rest, 1 s: pressure error %.4f / %.4f rho0 g H, energy change %.2e / %.2e rho0 g H^2 W / 2 (Molteni / Fourtakas)\n",
              molteni.pressure_error, fourtakas.pressure_error, molteni.energy_change, fourtakas.energy_change);
  EXPECT_LT(fourtakas.pressure_error, molteni.pressure_error);
  EXPECT_LT(std::abs(fourtakas.energy_change), 0.5 * std::abs(molteni.energy_change));
}

// Two fluid particles 0.5 dp apart under tension (P = -3.9 kPa, rho = 0.99 rho0) with no other
// neighbours: the pressure term of (16) pulls them together (the tensile instability's
// mechanism); the artificial pressure (20)-(21) at eps = 0.2, n = 4, grows as f^4 = 10.7 here and
// makes the pair repel. (At 0.8 dp, f^4 = 3.2, it only weakens the pull, by 64 %.)
TEST(Methods, ArtificialPressureTurnsTensionIntoRepulsion) {
  auto separating_acceleration = [](bool artificial_pressure) {
    const double dp = 0.01;
    ParticleStore s;
    s.add(Particle{0.0, 0.0, 0.0, 0.0, 990.0, 0.0, 1000.0 * dp * dp, 1.3 * dp});
    s.add(Particle{0.5 * dp, 0.0, 0.0, 0.0, 990.0, 0.0, 1000.0 * dp * dp, 1.3 * dp});
    SolverOptions o;
    o.kernel = CubicSpline{};
    o.eos = {1000.0, 20.0, 7.0, 0.0};
    o.gravity_y = 0.0;
    if (artificial_pressure) o.artificial_pressure = ArtificialPressureOptions{};
    Solver solver(s, o);
    EXPECT_LT(s.p[0], 0.0);
    return s.ax[1] - s.ax[0];  // > 0: apart
  };
  EXPECT_LT(separating_acceleration(false), 0.0);
  EXPECT_GT(separating_acceleration(true), 0.0);
}

}  // namespace
}  // namespace sph
