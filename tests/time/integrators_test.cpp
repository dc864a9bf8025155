// The schemes on systems with a known solution, their stages driven by stand-ins for the solver's
// services (`rates` for the density groups, `forces` for the forces): a harmonic oscillator
// a = -omega^2 x (x(0) = 1, v(0) = 0, x(t) = cos(omega t)), and a sound wave's pair of density and
// velocity, drho/dt = -omega v, dv/dt = omega (rho - rho0). And the lists of stages themselves,
// and both schemes in time bins on oscillators of different frequencies, coupled and not.
#include "sph/time/scheme.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace sph {
namespace {

constexpr double omega = 2.0;

// The solver's side of a step, as two callbacks: the density groups and the forces.
class Services final : public StepServices {
 public:
  Services(std::function<void()> rates, std::function<void()> forces) : rates_(std::move(rates)), forces_(std::move(forces)) {}
  void search(bool) override { listed.clear(); }
  void search_listed(std::span<const std::uint8_t> l) override { listed.assign(l.begin(), l.end()); }
  void evaluate(PassGroup group) override {
    if (group == PassGroup::density || group == PassGroup::density_rate) rates_();
    if (group == PassGroup::forces) forces_();
  }
  void move_boundaries(double, double) override {}
  void shift(double) override {}
  void shift_each(std::span<const double>) override {}
  void change_particles() override {}
  double own_time_step(std::size_t i) const override { return own ? own(i) : std::numeric_limits<double>::infinity(); }
  std::function<double(std::size_t)> own;  // the particles' own step limits (none: unlimited)
  // The particles the last search listed (empty: all), which the callbacks evaluate.
  std::vector<std::uint8_t> listed;
  bool evaluates(std::size_t i) const { return listed.empty() || listed[i]; }

 private:
  std::function<void()> rates_, forces_;
};

// A scheme stepping a store with its own services.
struct Stepper {
  Scheme scheme;
  Services services;
  std::size_t steps = 0;
  double t = 0.0;
  Stepper(IntegratorKind kind, ParticleStore& s, std::function<void()> rates, std::function<void()> forces,
          SchemeOptions options = {})
      : scheme(kind, options), services(std::move(rates), std::move(forces)) {
    scheme.enable_fields(s);
  }
  void start(ParticleStore& s) { scheme.evaluate_initial_state(s, services); }
  void step(ParticleStore& s, double dt) {
    scheme.step(s, t, dt, steps++, services);
    t += dt;
  }
};

struct Oscillator {
  ParticleStore store;
  Stepper stepper;
  explicit Oscillator(IntegratorKind kind)
      : stepper(kind, store, [this] { store.drho_dt[0] = 0.0; }, [this] { evaluate(); }) {
    store.add(Particle{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0});
    stepper.scheme.enable_fields(store);
    stepper.start(store);
  }
  void evaluate() {
    store.ax[0] = -omega * omega * store.x[0];
    store.ay[0] = 0.0;
  }
  void step(double dt) { stepper.step(store, dt); }
  double energy() const { return 0.5 * (store.vx[0] * store.vx[0] + omega * omega * store.x[0] * store.x[0]); }
};

// Position error at t = 3 for a given step count.
double error_at_t3(IntegratorKind kind, int steps) {
  Oscillator osc(kind);
  const double dt = 3.0 / steps;
  for (int k = 0; k < steps; ++k) osc.step(dt);
  return std::abs(osc.store.x[0] - std::cos(omega * 3.0));
}

class IntegratorTest : public ::testing::TestWithParam<IntegratorKind> {};

// Halving dt divides the error by 4 (observed order within 2 +- 0.1) for both schemes.
TEST_P(IntegratorTest, SecondOrderConvergence) {
  const double e1 = error_at_t3(GetParam(), 200), e2 = error_at_t3(GetParam(), 400), e3 = error_at_t3(GetParam(), 800);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.1);
}

// Symplectic: over 10^5 steps (about 3200 periods at omega dt = 0.2) the energy error stays
// bounded at O((omega dt)^2) with no drift: the largest error in the last tenth of the run is no
// larger than in the first tenth (plus 1%).
TEST_P(IntegratorTest, BoundedEnergyErrorOverLongRun) {
  Oscillator osc(GetParam());
  const double dt = 0.1, e0 = osc.energy();
  const int steps = 100000;
  double early = 0.0, late = 0.0;
  for (int k = 0; k < steps; ++k) {
    osc.step(dt);
    const double err = std::abs(osc.energy() - e0) / e0;
    if (k < steps / 10) early = std::max(early, err);
    if (k >= steps - steps / 10) late = std::max(late, err);
  }
  const double bound = (omega * dt) * (omega * dt);  // (omega dt)^2 = 0.04
  EXPECT_LT(early, bound);
  EXPECT_LT(late, bound);
  EXPECT_LT(late, 1.01 * early);
}

// The sound wave: the density rate depends on the velocity, the force on the density. Verlet
// drifts the density around the kick with the velocity of each half (Stormer-Verlet for the pair),
// so the wave's energy stays bounded over 10^5 steps at omega dt = 0.2, as the oscillator's.
// Leapfrog (Liu & Liu) takes the rate at t^n from a velocity extrapolated half a step: it
// amplifies the wave a little each step (an undamped SPH fluid needs some dissipation with it).
double sound_wave_energy_growth(IntegratorKind kind) {
  ParticleStore s;
  s.add(Particle{0.0, 0.0, 0.0, 0.0, 1001.0, 0.0, 1.0, 1.0});
  auto rates = [&] { s.drho_dt[0] = -omega * s.vx[0]; };
  auto forces = [&] { s.ax[0] = omega * (s.rho[0] - 1000.0); s.ay[0] = 0.0; };
  Stepper stepper(kind, s, rates, forces);
  stepper.start(s);
  auto energy = [&] { return s.vx[0] * s.vx[0] + (s.rho[0] - 1000.0) * (s.rho[0] - 1000.0); };
  const double e0 = energy();
  double late = 0.0;
  const int steps = 100000;
  for (int k = 0; k < steps; ++k) {
    stepper.step(s, 0.1);
    if (k >= steps - steps / 10) late = std::max(late, energy() / e0 - 1.0);
  }
  return late;
}

TEST(Verlet, SoundWaveKeepsItsEnergy) { EXPECT_LT(sound_wave_energy_growth(IntegratorKind::verlet), 0.04); }

TEST(Leapfrog, SoundWaveGrowsSlowly) { EXPECT_GT(sound_wave_energy_growth(IntegratorKind::leapfrog), 0.04); }

INSTANTIATE_TEST_SUITE_P(BothSchemes, IntegratorTest,
                         ::testing::Values(IntegratorKind::leapfrog, IntegratorKind::verlet),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// The paper's printed Verlet kick, v^1 = v^0 + dt/2 f(x^{1/2}), is not consistent: it integrates
// x'' = -(omega^2/2) x. At t = 3 it is off by O(1), while the full kick is within 1e-5.
TEST(Verlet, PrintedHalfKickIsInconsistent) {
  double x = 1.0, v = 0.0;
  const int steps = 3000;
  const double dt = 3.0 / steps;
  for (int k = 0; k < steps; ++k) {
    x += 0.5 * dt * v;
    v += 0.5 * dt * (-omega * omega * x);
    x += 0.5 * dt * v;
  }
  EXPECT_NEAR(x, std::cos(omega / std::sqrt(2.0) * 3.0), 1e-4);  // the slower oscillator
  EXPECT_GT(std::abs(x - std::cos(omega * 3.0)), 0.5);
  EXPECT_LT(error_at_t3(IntegratorKind::verlet, steps), 1e-5);
}

// Wall particles keep position and velocity; their density follows the continuity rate.
TEST_P(IntegratorTest, WallParticlesStayPutButIntegrateDensity) {
  ParticleStore s;
  s.add(Particle{0.5, 0.25, 0.0, 0.0, 1000.0, 0.0, 1.0, 0.1, ParticleKind::wall});
  Stepper stepper(GetParam(), s, [&] { s.drho_dt[0] = 100.0; }, [&] { s.ax[0] = 5.0; });
  stepper.start(s);
  for (int k = 0; k < 10; ++k) stepper.step(s, 0.01);
  EXPECT_EQ(s.x[0], 0.5);
  EXPECT_EQ(s.y[0], 0.25);
  EXPECT_EQ(s.vx[0], 0.0);
  EXPECT_NEAR(s.rho[0], 1000.0 + 10 * 0.01 * 100.0, 1e-9);
}

// (26), dh/dt = -(h / (2 rho)) drho/dt, integrated with the density over a 10 % compression at
// a constant rate, ends where (24) says, h0 sqrt(rho0 / rho), within 1e-4. Verlet's h update is an
// explicit step in each density drift, first order in dt; leapfrog's staggered h is second order.
double smoothing_length_error(IntegratorKind kind, int steps) {
  ParticleStore s;
  s.add(Particle{0.0, 0.0, 0.0, 0.0, 1000.0, 0.0, 1.0, 0.013});
  SchemeOptions options;
  options.integrate_smoothing_length = true;
  Stepper stepper(kind, s, [&] { s.drho_dt[0] = 100.0; }, [&] { s.ax[0] = 0.0; }, options);
  stepper.start(s);
  for (int k = 0; k < steps; ++k) stepper.step(s, 1.0 / steps);
  EXPECT_NEAR(s.rho[0], 1100.0, 1e-9);
  return std::abs(s.h[0] / (0.013 * std::sqrt(1000.0 / s.rho[0])) - 1.0);
}

TEST_P(IntegratorTest, IntegratedSmoothingLengthFollowsTheDensity) {
  const double coarse = smoothing_length_error(GetParam(), 100), fine = smoothing_length_error(GetParam(), 200);
  std::printf("%s: (26) against (24) after a 10%% compression: %.2e (100 steps), %.2e (200 steps)\n",
              std::string(to_string(GetParam())).c_str(), coarse, fine);
  EXPECT_LT(coarse, 1e-4);
  EXPECT_LT(fine, 0.6 * coarse);
}

std::vector<std::string> names(const Scheme& scheme) {
  std::vector<std::string> n;
  for (const Stage& stage : scheme.stages()) n.push_back(stage_name(stage));
  return n;
}

// A scheme reads as the algorithm: the default lists, and the stages the methods add.
TEST(Scheme, StagesReadAsTheAlgorithm) {
  using V = std::vector<std::string>;
  EXPECT_EQ(names(Scheme(IntegratorKind::verlet, {})),
            (V{"drift 1/2", "search", "evaluate density", "drift_density 1/2", "evaluate forces", "kick", "drift 1/2",
               "evaluate density_rate", "drift_density 1/2", "change_particles"}));
  EXPECT_EQ(names(Scheme(IntegratorKind::leapfrog, {})),
            (V{"search", "evaluate density", "evaluate forces", "leapfrog_kick", "leapfrog_drift", "leapfrog_predict",
               "change_particles"}));
  SchemeOptions summation;
  summation.continuity = false;
  EXPECT_EQ(names(Scheme(IntegratorKind::verlet, summation)),
            (V{"drift 1/2", "search", "evaluate density", "evaluate forces", "kick", "drift 1/2", "change_particles"}));
  SchemeOptions methods;
  methods.smoothing_length_from_state = methods.pilot_density = methods.shifting = true;
  methods.density_filter_interval = 30;
  EXPECT_EQ(names(Scheme(IntegratorKind::verlet, methods)),
            (V{"drift 1/2", "pilot_search", "evaluate pilot_density", "evaluate smoothing_length", "search",
               "evaluate density_filter every 30 steps", "evaluate density", "drift_density 1/2", "evaluate forces",
               "kick", "drift 1/2", "evaluate density_rate", "drift_density 1/2", "shift", "change_particles"}));
  EXPECT_EQ(names(Scheme(IntegratorKind::leapfrog, methods)),
            (V{"pilot_search", "evaluate pilot_density", "evaluate smoothing_length", "search",
               "evaluate density_filter every 30 steps", "evaluate density", "evaluate forces", "leapfrog_kick",
               "leapfrog_drift", "shift", "leapfrog_predict", "change_particles"}));
}

// A group with an interval runs on steps 0, N, 2N, ... only.
TEST(Scheme, IntervalStagesRunEveryNthStep) {
  ParticleStore s;
  s.add(Particle{0.0, 0.0, 0.0, 0.0, 1000.0, 0.0, 1.0, 0.013});
  SchemeOptions options;
  options.density_filter_interval = 3;
  struct Counting final : StepServices {
    std::vector<std::size_t> filtered;
    std::size_t step = 0;
    void search(bool) override {}
    void search_listed(std::span<const std::uint8_t>) override {}
    void evaluate(PassGroup group) override {
      if (group == PassGroup::density_filter) filtered.push_back(step);
    }
    void move_boundaries(double, double) override {}
    void shift(double) override {}
    void shift_each(std::span<const double>) override {}
    void change_particles() override {}
    double own_time_step(std::size_t) const override { return std::numeric_limits<double>::infinity(); }
  } services;
  Scheme scheme(IntegratorKind::verlet, options);
  scheme.enable_fields(s);
  for (services.step = 0; services.step < 7; ++services.step) scheme.step(s, 0.0, 1e-3, services.step, services);
  EXPECT_EQ(services.filtered, (std::vector<std::size_t>{0, 3, 6}));
}

// Local time stepping (binned_leapfrog.cpp, binned_verlet.cpp) on oscillators a_i = -omega_i^2 x_i
// + kappa sum_j (x_j - x_i), each particle in a bin set by hand: only the particles the last search
// listed are evaluated, as the solver's passes do.
SchemeOptions with_bins() {
  SchemeOptions options;
  options.time_bins = true;
  return options;
}

struct BinnedOscillators {
  ParticleStore store;
  Scheme scheme;
  std::vector<double> omega;
  double kappa;
  Services services;
  std::vector<int> evaluations;  // of each particle's forces
  std::size_t steps = 0;
  double t = 0.0;
  BinnedOscillators(std::vector<double> frequencies, std::vector<std::uint8_t> bins, double coupling,
                    IntegratorKind kind = IntegratorKind::leapfrog)
      : scheme(kind, with_bins()), omega(std::move(frequencies)), kappa(coupling),
        services([this] { rates(); }, [this] { forces(); }) {
    for (std::size_t i = 0; i < omega.size(); ++i) store.add(Particle{1.0 / (1.0 + double(i)), 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0});
    scheme.enable_fields(store);
    store.enable(OptionalField::time_bin);
    store.bin = std::move(bins);
    scheme.evaluate_initial_state(store, services);
  }
  void rates() {
    for (std::size_t i = 0; i < store.size(); ++i)
      if (services.evaluates(i)) store.drho_dt[i] = 0.0;
  }
  void forces() {
    evaluations.resize(store.size());
    for (std::size_t i = 0; i < store.size(); ++i) {
      if (!services.evaluates(i)) continue;
      ++evaluations[i];
      double a = -omega[i] * omega[i] * store.x[i];
      for (std::size_t j = 0; j < store.size(); ++j) a += kappa * (store.x[j] - store.x[i]);
      store.ax[i] = a;
      store.ay[i] = 0.0;
    }
  }
  void step(double dt) {
    const int depth = *std::max_element(store.bin.begin(), store.bin.end());
    StepProfile profile;
    scheme.step_in_bins(store, t, BinChoice{dt, depth, TimeStepLimit::fixed}, steps++, services, profile);
    t += dt;
  }
  void run_to(double end, int coarse_steps) {
    for (int k = 0; k < coarse_steps; ++k) step(end / coarse_steps);
  }
};

// One bin is leapfrog (19) stage for stage: the same numbers, bit for bit.
TEST(TimeBins, OneBinIsTheLeapfrog) {
  BinnedOscillators binned({1.0, 3.0}, {0, 0}, 0.5);
  BinnedOscillators plain({1.0, 3.0}, {0, 0}, 0.5);
  for (int k = 0; k < 300; ++k) {
    binned.step(0.01);
    plain.scheme.step(plain.store, plain.t, 0.01, plain.steps++, plain.services);
    plain.t += 0.01;
  }
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(binned.store.x[i], plain.store.x[i]);
    EXPECT_EQ(binned.store.vx[i], plain.store.vx[i]);
    EXPECT_EQ(binned.store.vx_half[i], plain.store.vx_half[i]);
  }
}

// Binned Verlet with every particle in bin 1 of a coarse step dt is Verlet at dt / 2, bit for bit:
// its events are the fine steps' midpoints and ends, each particle evaluated at each midpoint.
TEST(TimeBins, VerletWithEveryParticleInTheFinerBinIsVerletAtTheFineStep) {
  BinnedOscillators binned({1.0, 3.0}, {1, 1}, 0.5, IntegratorKind::verlet);
  BinnedOscillators plain({1.0, 3.0}, {0, 0}, 0.5, IntegratorKind::verlet);
  binned.evaluations.assign(2, 0);
  for (int k = 0; k < 300; ++k) {
    binned.step(0.01);
    for (int half = 0; half < 2; ++half) {
      plain.scheme.step(plain.store, plain.t, 0.005, plain.steps++, plain.services);
      plain.t += 0.005;
    }
  }
  EXPECT_EQ(binned.evaluations, (std::vector<int>{600, 600}));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(binned.store.x[i], plain.store.x[i]);
    EXPECT_EQ(binned.store.vx[i], plain.store.vx[i]);
  }
}

class TimeBinsTest : public ::testing::TestWithParam<IntegratorKind> {};

INSTANTIATE_TEST_SUITE_P(BothSchemes, TimeBinsTest, ::testing::Values(IntegratorKind::leapfrog, IntegratorKind::verlet),
                         [](const auto& p) { return std::string(to_string(p.param)); });

// Two independent oscillators, omega = 1 in bin 0 and omega = 4 in bin 2 (a quarter of the coarse
// step, the same omega tau): each converges at second order (observed 2 +- 0.1) to cos(omega t).
TEST_P(TimeBinsTest, EachBinConvergesAtSecondOrder) {
  std::array<std::array<double, 2>, 3> error{};
  for (int r = 0; r < 3; ++r) {
    BinnedOscillators o({1.0, 4.0}, {0, 2}, 0.0, GetParam());
    o.run_to(3.0, 100 << r);
    for (std::size_t i = 0; i < 2; ++i) error[r][i] = std::abs(o.store.x[i] - std::cos(o.omega[i] * 3.0) / (1.0 + double(i)));
  }
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(std::log2(error[0][i] / error[1][i]), 2.0, 0.1) << "particle " << i;
    EXPECT_NEAR(std::log2(error[1][i] / error[2][i]), 2.0, 0.1) << "particle " << i;
  }
}

// Coupled across bins (omega 1 in bin 0, omega 3 in bin 1, kappa = 1): the slow particle's force
// reads the fast one's drifted position, the fast one's the slow one's. Against the same scheme
// unbinned at a step 200 times finer, both converge at second order (observed 2 +- 0.25).
TEST_P(TimeBinsTest, CoupledBinsConvergeAtSecondOrder) {
  BinnedOscillators reference({1.0, 3.0}, {0, 0}, 1.0, GetParam());
  reference.run_to(3.0, 60000);
  std::array<std::array<double, 2>, 3> binned{}, fine{};
  for (int r = 0; r < 3; ++r) {
    BinnedOscillators b({1.0, 3.0}, {0, 1}, 1.0, GetParam()), f({1.0, 3.0}, {0, 0}, 1.0, GetParam());
    b.run_to(3.0, 150 << r);
    f.run_to(3.0, 300 << r);
    for (std::size_t i = 0; i < 2; ++i) {
      binned[r][i] = std::abs(b.store.x[i] - reference.store.x[i]);
      fine[r][i] = std::abs(f.store.x[i] - reference.store.x[i]);
    }
  }
  for (std::size_t i = 0; i < 2; ++i) {
    std::printf("%s, particle %zu: binned %.3e %.3e %.3e, unbinned at the fine step %.3e %.3e %.3e\n",
                std::string(to_string(GetParam())).c_str(), i, binned[0][i],
                binned[1][i], binned[2][i], fine[0][i], fine[1][i], fine[2][i]);
    EXPECT_NEAR(std::log2(binned[0][i] / binned[1][i]), 2.0, 0.25) << "particle " << i;
    EXPECT_NEAR(std::log2(binned[1][i] / binned[2][i]), 2.0, 0.25) << "particle " << i;
  }
}

// A particle whose own limit falls below its bin's step moves into a finer bin as soon as its step
// ends: in bin 1 of a coarse step of four sub-steps it is evaluated twice (leapfrog: at the ends of
// sub-steps 2 and 4; Verlet: in the middle of its two steps); asking for a quarter of the coarse
// step after its first, three times (its first step, then two quarters), and it ends in bin 2.
TEST_P(TimeBinsTest, AParticleThatNeedsAShorterStepIsWokenIntoAFinerBin) {
  for (const bool limited : {false, true}) {
    BinnedOscillators o({1.0, 1.0, 1.0}, {0, 1, 2}, 0.0, GetParam());
    if (limited) o.services.own = [](std::size_t i) { return i == 1 ? 0.1 / 4 : 1.0; };
    o.evaluations.assign(3, 0);
    o.step(0.1);
    EXPECT_EQ(o.evaluations, (std::vector<int>{1, limited ? 3 : 2, 4}));
    EXPECT_EQ(o.store.bin[1], limited ? 2 : 1);
  }
}

}  // namespace
}  // namespace sph
