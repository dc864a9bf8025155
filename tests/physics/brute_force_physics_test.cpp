// The passes against a direct O(N^2) loop written here from the formulas, field by field (SWIFT's
// test27cells is the model), on a few hundred disordered particles of mixed resolution: a jittered
// lattice with a wall along the bottom, a fifth of the fluid particles "split" (a quarter of the
// mass, half the spacing and h), h varied by +-25 %, densities by +-2 % (so that pressures have
// both signs) and random velocities. Every term of the momentum and density-rate passes is on.
// Tolerance: each field within 1e-10 of its largest magnitude (the two loops add the same pairs in
// the same order, but through different algebra).
//
// And the pairwise terms conserve what they should, to round-off, on the same particles without
// the wall: momentum (artificial pressure, the Lennard-Jones force between fluid pairs) and
// sum_i V_i rho_i (density diffusion, both forms).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sph/boundary/adami_walls.hpp"
#include "sph/kernels/kernels.hpp"
#include "sph/neighbours/brute_force.hpp"
#include "sph/physics/equation_of_state.hpp"
#include "sph/physics/momentum.hpp"
#include "sph/physics/pair_geometry.hpp"
#include "sph/physics/rates.hpp"
#include "sph/physics/smoothing_length.hpp"
#include "sph/physics/summation_density.hpp"
#include "sph/physics/terms/artificial_pressure_monaghan2000.hpp"
#include "sph/physics/terms/artificial_viscosity_monaghan1992.hpp"
#include "sph/physics/terms/continuity.hpp"
#include "sph/physics/terms/density_diffusion.hpp"
#include "sph/physics/terms/laminar_viscosity_morris1997.hpp"
#include "sph/physics/terms/newtonian_stress.hpp"
#include "sph/physics/terms/pressure_force.hpp"
#include "sph/physics/terms/repulsion_lennard_jones_monaghan1994.hpp"
#include "support/kernel_tolerances.hpp"

namespace sph {
namespace {

constexpr double dp = 0.01, rho0 = 1000.0, c0 = 20.0, mu = 1e-3, alpha = 0.05;
constexpr double g_x = 0.0, g_y = -9.81;
constexpr double lj_strength = 0.3, lj_r0 = 1.0;  // beta v_max^2 [m^2/s^2], r0 in units of dp_ij
const TaitEquationOfState eos{rho0, c0, 7.0, 0.0};

ParticleStore disordered_particles(bool with_wall, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Particle> ps;
  const int n = 20;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      const bool wall = with_wall && row < 3;
      const bool split = !wall && (row * n + col) % 5 == 0;
      const double spacing = split ? 0.5 * dp : dp;
      Particle q;
      q.x = (col + 0.5 + (wall ? 0.0 : 0.25 * u(rng))) * dp;
      q.y = (row + 0.5 + (wall ? 0.0 : 0.25 * u(rng))) * dp;
      q.m = rho0 * spacing * spacing;
      q.h = 1.3 * spacing * (1.0 + 0.25 * u(rng));
      q.rho = rho0 * (1.0 + 0.02 * u(rng));
      q.p = eos.pressure(q.rho);
      q.vx = wall ? 0.0 : 0.1 * u(rng);
      q.vy = wall ? 0.0 : 0.1 * u(rng);
      q.kind = wall ? ParticleKind::wall : ParticleKind::fluid;
      ps.push_back(q);
    }
  ParticleStore s;
  s.add(ps);
  for (const OptionalField f : {OptionalField::acceleration, OptionalField::density_rate, OptionalField::strain_rate,
                                OptionalField::reference_smoothing_length})
    s.enable(f);
  s.h0 = s.h;
  return s;
}

// The largest |a - b| over a field, in units of the field's largest |b|.
double relative_error(const std::vector<double>& a, const std::vector<double>& b) {
  double err = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    err = std::max(err, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return scale > 0.0 ? err / scale : err;
}

double power(double x, int n) { return std::pow(x, n); }

// The reference: every pair, every formula, straight from the equations.
template <class K>
struct Reference {
  const K& kernel;
  const ParticleStore& s;
  std::size_t n() const { return s.size(); }
  bool fluid(std::size_t i) const { return s.kind[i] == ParticleKind::fluid; }
  double spacing(std::size_t i) const { return std::sqrt(s.m[i] / rho0); }
  template <class F>
  void pairs(std::size_t i, F&& f) const {  // f(j, dx, dy, r, h_ij) for every j within reach
    for (std::size_t j = 0; j < n(); ++j) {
      if (j == i) continue;
      const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j], r = std::hypot(dx, dy), h = 0.5 * (s.h[i] + s.h[j]);
      if (r < K::support * h) f(j, dx, dy, r, h);
    }
  }

  // drho/dt of (17) + diffusion; boundary particles see fluid neighbours only.
  std::vector<double> density_rate(bool hydrostatic, double delta) const {
    std::vector<double> out(n());
    for (std::size_t i = 0; i < n(); ++i)
      pairs(i, [&](std::size_t j, double dx, double dy, double r, double h) {
        if (!fluid(i) && !fluid(j)) return;
        const double F = kernel.grad_factor(r, h);
        out[i] += s.m[j] * ((s.vx[i] - s.vx[j]) * F * dx + (s.vy[i] - s.vy[j]) * F * dy);
        if (!fluid(i) || !fluid(j)) return;
        double drho = s.rho[i] - s.rho[j];
        if (hydrostatic) drho -= rho0 * (g_x * dx + g_y * dy) / (c0 * c0);
        out[i] += 2.0 * delta * h * c0 * drho * (s.m[j] / s.rho[j]) * F * r * r / (r * r + 0.01 * h * h);
      });
    return out;
  }
  // The three components of the strain rate.
  std::array<std::vector<double>, 3> strain_rate() const {
    std::array<std::vector<double>, 3> eps{std::vector<double>(n()), std::vector<double>(n()), std::vector<double>(n())};
    for (std::size_t i = 0; i < n(); ++i) {
      double grad[2][2] = {{0, 0}, {0, 0}};  // grad[a][b] = sum V_j v_ji^b dW/dx^a
      pairs(i, [&](std::size_t j, double dx, double dy, double r, double h) {
        if (!fluid(i) && !fluid(j)) return;
        const double F = kernel.grad_factor(r, h), V = s.m[j] / s.rho[j];
        const double v[2] = {s.vx[j] - s.vx[i], s.vy[j] - s.vy[i]}, gw[2] = {F * dx, F * dy};
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) grad[a][b] += V * v[b] * gw[a];
      });
      const double div = grad[0][0] + grad[1][1];
      eps[0][i] = 2.0 * grad[0][0] - 2.0 / 3.0 * div;
      eps[1][i] = grad[0][1] + grad[1][0];
      eps[2][i] = 2.0 * grad[1][1] - 2.0 / 3.0 * div;
    }
    return eps;
  }
  // Every force term of the momentum equation on fluid particles, with gravity.
  std::array<std::vector<double>, 2> acceleration(bool lj_fluid_pairs) const {
    const auto eps = strain_rate();
    std::array<std::vector<double>, 2> a{std::vector<double>(n()), std::vector<double>(n())};
    auto R = [&](std::size_t i) {
      const double p = s.p[i] / (s.rho[i] * s.rho[i]);
      return p < 0.0 ? 0.2 * -p : 0.01 * p;
    };
    for (std::size_t i = 0; i < n(); ++i) {
      if (!fluid(i)) continue;
      pairs(i, [&](std::size_t j, double dx, double dy, double r, double h) {
        const double F = kernel.grad_factor(r, h), gx = F * dx, gy = F * dy;
        const double ri2 = s.rho[i] * s.rho[i], rj2 = s.rho[j] * s.rho[j];
        double scalar = s.p[i] / ri2 + s.p[j] / rj2;  // pressure (16)
        const double vdotx = (s.vx[i] - s.vx[j]) * dx + (s.vy[i] - s.vy[j]) * dy;
        if (vdotx < 0.0) scalar += -alpha * c0 * (h * vdotx / (r * r + 0.01 * h * h)) / (0.5 * (s.rho[i] + s.rho[j]));
        const double f = kernel.W(r, h) / kernel.W(0.5 * (spacing(i) + spacing(j)), h);
        scalar += (R(i) + R(j)) * power(f, 4);  // artificial pressure (21)
        a[0][i] -= s.m[j] * scalar * gx;
        a[1][i] -= s.m[j] * scalar * gy;
        const double txx = mu * (eps[0][i] / ri2 + eps[0][j] / rj2), txy = mu * (eps[1][i] / ri2 + eps[1][j] / rj2),
                     tyy = mu * (eps[2][i] / ri2 + eps[2][j] / rj2);
        a[0][i] += s.m[j] * (txx * gx + txy * gy);
        a[1][i] += s.m[j] * (txy * gx + tyy * gy);
        const double r0 = lj_r0 * 0.5 * (spacing(i) + spacing(j));
        if ((lj_fluid_pairs || !fluid(j)) && r < r0) {  // (22)
          const double weight = fluid(j) ? 2.0 * s.m[j] / (s.m[i] + s.m[j]) : 1.0;
          const double lj = weight * lj_strength * (power(r0 / r, 12) - power(r0 / r, 6)) / (r * r);
          a[0][i] += lj * dx;
          a[1][i] += lj * dy;
        }
      });
      a[0][i] += g_x;
      a[1][i] += g_y;
    }
    return a;
  }
  std::vector<double> summation_density() const {
    std::vector<double> out(n());
    for (std::size_t i = 0; i < n(); ++i) {
      out[i] = s.m[i] * kernel.W(0.0, s.h[i]);
      pairs(i, [&](std::size_t j, double, double, double r, double h) { out[i] += s.m[j] * kernel.W(r, h); });
      if (!fluid(i)) out[i] = std::max(out[i], rho0);
    }
    return out;
  }
  std::vector<double> shepard_density() const {
    std::vector<double> out(s.rho);
    for (std::size_t i = 0; i < n(); ++i) {
      if (!fluid(i)) continue;
      double num = s.m[i] * kernel.W(0.0, s.h[i]), den = num / s.rho[i];
      pairs(i, [&](std::size_t j, double, double, double r, double h) {
        if (!fluid(j)) return;
        num += s.m[j] * kernel.W(r, h);
        den += s.m[j] / s.rho[j] * kernel.W(r, h);
      });
      out[i] = num / den;
    }
    return out;
  }
  // AKDE (27) with h0 = the particles' h.
  std::vector<double> akde_h(double k, double e) const {
    std::vector<double> pilot(n());
    double log_sum = 0.0;
    int fluid_count = 0;
    for (std::size_t i = 0; i < n(); ++i) {
      if (!fluid(i)) continue;
      pilot[i] = s.m[i] * kernel.W(0.0, s.h0[i]);
      pairs(i, [&](std::size_t j, double, double, double r, double) { pilot[i] += s.m[j] * kernel.W(r, 0.5 * (s.h0[i] + s.h0[j])); });
      log_sum += std::log(pilot[i]);
      ++fluid_count;
    }
    const double g = std::exp(log_sum / fluid_count);
    std::vector<double> h(s.h);
    for (std::size_t i = 0; i < n(); ++i)
      if (fluid(i)) h[i] = k * std::pow(pilot[i] / g, -e) * s.h0[i];
    return h;
  }
};

template <class K>
class BruteForcePhysics : public ::testing::Test {
 protected:
  K kernel{};
  ParticleStore particles = disordered_particles(true);
  NeighbourList neighbours;
  KernelPairGeometry<K, false> pairs{kernel, {}, rho0};
  void SetUp() override {
    BruteForceSearch().build({particles.x, particles.y, particles.h, K::support}, neighbours);
    pairs.capture(particles, neighbours, {.W = true, .kernel_ratio = true});
  }
  Reference<K> reference() const { return {kernel, particles}; }
};

TYPED_TEST_SUITE(BruteForcePhysics, KernelTestTypes);

constexpr double tolerance = 1e-10;

TYPED_TEST(BruteForcePhysics, DensityAndStrainRates) {
  ParticleStore& s = this->particles;
  DensityDiffusion<false> molteni;
  molteni.delta = 0.1;
  molteni.c0 = c0;
  RatesPass<Continuity, StrainRate, DensityDiffusion<false>>(this->pairs, {}, {}, molteni).run(s, this->neighbours);
  EXPECT_LT(relative_error(s.drho_dt, this->reference().density_rate(false, 0.1)), tolerance);
  const auto eps = this->reference().strain_rate();
  EXPECT_LT(relative_error(s.eps_xx, eps[0]), tolerance);
  EXPECT_LT(relative_error(s.eps_xy, eps[1]), tolerance);
  EXPECT_LT(relative_error(s.eps_yy, eps[2]), tolerance);

  DensityDiffusion<true> fourtakas;
  fourtakas.delta = 0.1;
  fourtakas.c0 = c0;
  fourtakas.hydrostatic_x = rho0 * g_x / (c0 * c0);
  fourtakas.hydrostatic_y = rho0 * g_y / (c0 * c0);
  RatesPass<Continuity, DensityDiffusion<true>>(this->pairs, {}, fourtakas).run(s, this->neighbours);
  EXPECT_LT(relative_error(s.drho_dt, this->reference().density_rate(true, 0.1)), tolerance);
}

TYPED_TEST(BruteForcePhysics, AccelerationWithEveryTerm) {
  ParticleStore& s = this->particles;
  RatesPass<StrainRate>(this->pairs, {}).run(s, this->neighbours);
  auto run = [&](auto lj) {
    NewtonianStressForce newtonian;
    newtonian.mu = mu;
    ArtificialViscosity viscosity;
    viscosity.alpha = alpha;
    viscosity.c0 = c0;
    lj.strength = lj_strength;
    lj.r0_over_dp = lj_r0;
    lj.rho0 = rho0;
    MomentumPass<PressureForce, NewtonianStressForce, ArtificialViscosity, ArtificialPressure, decltype(lj)>(
        this->pairs, Vec2{g_x, g_y}, {}, newtonian, viscosity, {}, lj)
        .run(s, this->neighbours);
  };
  run(LennardJonesRepulsion<false>{});
  auto a = this->reference().acceleration(false);
  EXPECT_LT(relative_error(s.ax, a[0]), tolerance);
  EXPECT_LT(relative_error(s.ay, a[1]), tolerance);
  run(LennardJonesRepulsion<true>{});
  a = this->reference().acceleration(true);
  EXPECT_LT(relative_error(s.ax, a[0]), tolerance);
  EXPECT_LT(relative_error(s.ay, a[1]), tolerance);
}

TYPED_TEST(BruteForcePhysics, SummationAndShepardDensity) {
  ParticleStore& s = this->particles;
  const std::vector<double> shepard = this->reference().shepard_density();
  const std::vector<double> summation = this->reference().summation_density();
  ShepardFilterPass<TypeParam>(this->kernel, this->pairs).run(s, this->neighbours);
  EXPECT_LT(relative_error(s.rho, shepard), tolerance);
  SummationDensityPass<TypeParam>(this->kernel, this->pairs, rho0).run(s, this->neighbours);
  EXPECT_LT(relative_error(s.rho, summation), tolerance);
}

TYPED_TEST(BruteForcePhysics, AdaptiveKernelDensityEstimate) {
  ParticleStore& s = this->particles;
  const std::vector<double> h = this->reference().akde_h(1.1, 0.5);
  std::vector<double> pilot;
  AkdePilotDensityPass<TypeParam, false>(this->kernel, {}, pilot).run(s, this->neighbours);
  AkdeSmoothingLengthPass(1.1, 0.5, pilot, OwnParticles{}).run(s, this->neighbours);  // every particle its own
  EXPECT_LT(relative_error(s.h, h), tolerance);
}

// Sum_i m_i a_i of a pass with one pairwise term, no gravity, over fluid particles only.
template <class Term, class K>
std::array<double, 3> total_force(Term term) {
  ParticleStore s = disordered_particles(false);
  NeighbourList list;
  KernelPairGeometry<K, false> pairs(K{}, {}, rho0);
  BruteForceSearch().build({s.x, s.y, s.h, K::support}, list);
  pairs.capture(s, list, {.kernel_ratio = true});
  MomentumPass<Term>(pairs, Vec2{}, std::move(term)).run(s, list);
  double fx = 0.0, fy = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    fx += s.m[i] * s.ax[i];
    fy += s.m[i] * s.ay[i];
    scale += s.m[i] * std::hypot(s.ax[i], s.ay[i]);
  }
  return {fx, fy, scale};
}

TYPED_TEST(BruteForcePhysics, PairwiseForcesConserveMomentum) {
  const auto ap = total_force<ArtificialPressure, TypeParam>(ArtificialPressure{});
  LennardJonesRepulsion<true> lj;
  lj.strength = lj_strength;
  lj.r0_over_dp = lj_r0;
  lj.rho0 = rho0;
  const auto rep = total_force<LennardJonesRepulsion<true>, TypeParam>(lj);
  LaminarViscosity laminar;
  laminar.mu = mu;
  const auto viscous = total_force<LaminarViscosity, TypeParam>(laminar);
  for (const auto& f : {ap, rep, viscous}) {
    ASSERT_GT(f[2], 0.0);  // the terms act
    EXPECT_LT(std::abs(f[0]), 1e-13 * f[2]);
    EXPECT_LT(std::abs(f[1]), 1e-13 * f[2]);
  }
}

TYPED_TEST(BruteForcePhysics, DensityDiffusionConservesTheVolumeWeightedDensity) {
  ParticleStore s = disordered_particles(false);
  NeighbourList list;
  KernelPairGeometry<TypeParam, false> geometry(TypeParam{}, {}, rho0);
  BruteForceSearch().build({s.x, s.y, s.h, TypeParam::support}, list);
  geometry.capture(s, list, {});
  auto check = [&](auto term) {
    term.delta = 0.1;
    term.c0 = c0;
    RatesPass<decltype(term)>(geometry, term).run(s, list);
    double total = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      total += s.m[i] / s.rho[i] * s.drho_dt[i];
      scale += s.m[i] / s.rho[i] * std::abs(s.drho_dt[i]);
    }
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(std::abs(total), 1e-13 * scale);
  };
  check(DensityDiffusion<false>{});
  DensityDiffusion<true> fourtakas;
  fourtakas.hydrostatic_y = rho0 * g_y / (c0 * c0);
  check(fourtakas);
}

// The adami walls (boundary/walls.hpp): each wall particle's pressure, density and ghost velocity
// from its fluid neighbours; then the viscous terms that read the ghost velocity, and Morris'
// laminar term, against the same sums written out.
TYPED_TEST(BruteForcePhysics, AdamiWallsAndTheViscousTermsThatReadThem) {
  ParticleStore& s = this->particles;
  s.enable(OptionalField::viscous_velocity);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == ParticleKind::wall) s.vx[i] = 0.02;  // a wall sliding along itself
  const Reference<TypeParam> ref = this->reference();
  std::vector<double> p(s.p), rho(s.rho), ux(s.vx), uy(s.vy);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (ref.fluid(i)) continue;
    double sum = 0, sp = 0, srx = 0, sry = 0, svx = 0, svy = 0;
    ref.pairs(i, [&](std::size_t j, double dx, double dy, double r, double h) {
      if (!ref.fluid(j)) return;
      const double w = this->kernel.W(r, h);
      sum += w, sp += s.p[j] * w, srx += s.rho[j] * dx * w, sry += s.rho[j] * dy * w, svx += s.vx[j] * w, svy += s.vy[j] * w;
    });
    if (sum == 0.0) {  // out of the fluid's reach
      p[i] = eos.pressure(rho0);
      rho[i] = rho0;
      continue;
    }
    p[i] = std::max((sp + g_x * srx + g_y * sry) / sum, eos.pressure(rho0));
    rho[i] = eos.density(p[i]);
    ux[i] = 2.0 * s.vx[i] - svx / sum;
    uy[i] = 2.0 * s.vy[i] - svy / sum;
  }
  const MovingWalls fixed({});
  WallGhostVelocityPass(this->pairs, WallSlip::no_slip).run(s, this->neighbours);
  WallPressurePass(this->pairs, eos, {g_x, g_y}, fixed).run(s, this->neighbours);
  EXPECT_LT(relative_error(s.p, p), tolerance);
  EXPECT_LT(relative_error(s.rho, rho), tolerance);
  EXPECT_LT(relative_error(s.viscous_vx, ux), tolerance);
  EXPECT_LT(relative_error(s.viscous_vy, uy), tolerance);

  std::vector<double> ax(s.size()), ay(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!ref.fluid(i)) continue;
    ref.pairs(i, [&](std::size_t j, double dx, double dy, double r, double h) {
      const double F = this->kernel.grad_factor(r, h);
      const double laminar = s.m[j] * 2.0 * mu / (s.rho[i] * s.rho[j]) * F * r * r / (r * r + 0.01 * h * h);
      double c = 0.0;  // Monaghan's Pi_ij of the ghost velocities
      const double vdotx = (ux[i] - ux[j]) * dx + (uy[i] - uy[j]) * dy;
      if (vdotx < 0.0) c = s.m[j] * (-alpha * c0 * (h * vdotx / (r * r + 0.01 * h * h)) / (0.5 * (s.rho[i] + s.rho[j])));
      ax[i] += laminar * (ux[i] - ux[j]) - c * F * dx;
      ay[i] += laminar * (uy[i] - uy[j]) - c * F * dy;
    });
  }
  LaminarViscosity laminar;
  laminar.mu = mu;
  laminar.ghost_walls = true;
  ArtificialViscosity viscosity;
  viscosity.alpha = alpha;
  viscosity.c0 = c0;
  viscosity.ghost_walls = true;
  MomentumPass<LaminarViscosity, ArtificialViscosity>(this->pairs, Vec2{}, laminar, viscosity).run(s, this->neighbours);
  EXPECT_LT(relative_error(s.ax, ax), tolerance);
  EXPECT_LT(relative_error(s.ay, ay), tolerance);
}

}  // namespace
}  // namespace sph
