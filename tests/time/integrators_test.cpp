// The integrators on systems with a known solution, driven through the solver's cycle (predict,
// density rate, before_forces, forces, correct, and the rate of the new velocity if the scheme
// asks for it): a harmonic oscillator a = -omega^2 x (x(0) = 1, v(0) = 0, x(t) = cos(omega t)),
// and a sound wave's pair of density and velocity, drho/dt = -omega v, dv/dt = omega (rho - rho0).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph/time/leapfrog.hpp"
#include "sph/time/verlet.hpp"

namespace sph {
namespace {

constexpr double omega = 2.0;

// One step of the solver's cycle; `rates` sets drho_dt from the state, `forces` sets ax, ay.
template <class Rates, class Forces>
void cycle(Integrator& integrator, ParticleStore& s, double dt, Rates rates, Forces forces) {
  integrator.predict(s, dt);
  rates();
  integrator.before_forces(s, dt);
  forces();
  integrator.correct(s, dt);
  if (integrator.drifts_density_after_kick()) {
    rates();
    integrator.after_kick(s, dt);
  }
}

struct Oscillator {
  ParticleStore store;
  std::unique_ptr<Integrator> integrator;
  explicit Oscillator(IntegratorKind kind) : integrator(make_integrator(kind)) {
    store.add(Particle{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0});
    integrator->enable_fields(store);
    evaluate();
  }
  void evaluate() {
    store.ax[0] = -omega * omega * store.x[0];
    store.ay[0] = 0.0;
    store.drho_dt[0] = 0.0;
  }
  void step(double dt) {
    cycle(*integrator, store, dt, [&] { store.drho_dt[0] = 0.0; }, [&] { evaluate(); });
  }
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
  auto integrator = make_integrator(kind);
  integrator->enable_fields(s);
  auto rates = [&] { s.drho_dt[0] = -omega * s.vx[0]; };
  auto forces = [&] { s.ax[0] = omega * (s.rho[0] - 1000.0); s.ay[0] = 0.0; };
  rates();
  forces();
  auto energy = [&] { return s.vx[0] * s.vx[0] + (s.rho[0] - 1000.0) * (s.rho[0] - 1000.0); };
  const double e0 = energy();
  double late = 0.0;
  const int steps = 100000;
  for (int k = 0; k < steps; ++k) {
    cycle(*integrator, s, 0.1, rates, forces);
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
  auto integrator = make_integrator(GetParam());
  integrator->enable_fields(s);
  for (int k = 0; k < 10; ++k) cycle(*integrator, s, 0.01, [&] { s.drho_dt[0] = 100.0; }, [&] { s.ax[0] = 5.0; });
  EXPECT_EQ(s.x[0], 0.5);
  EXPECT_EQ(s.y[0], 0.25);
  EXPECT_EQ(s.vx[0], 0.0);
  EXPECT_NEAR(s.rho[0], 1000.0 + 10 * 0.01 * 100.0, 1e-9);
}

}  // namespace
}  // namespace sph
