#include <stdexcept>
#include <string>

#include "sph/particles/parallel.hpp"
#include "sph/time/leapfrog.hpp"
#include "sph/time/verlet.hpp"

namespace sph {

namespace {
bool moves(const ParticleStore& s, std::size_t i) { return s.kind[i] == ParticleKind::fluid; }
}  // namespace

void Leapfrog::enable_fields(ParticleStore& s) const {
  s.enable(OptionalField::acceleration);
  s.enable(OptionalField::density_rate);
  s.enable(OptionalField::staggered);
}

void Leapfrog::predict(ParticleStore& s, double) {
  // v^n and rho^n were set by the previous correct(); the first step starts from the initial state.
  if (started_) return;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    s.vx_half[i] = s.vx[i];
    s.vy_half[i] = s.vy[i];
    s.rho_half[i] = s.rho[i];
  }
  started_ = true;
}

void Leapfrog::correct(ParticleStore& s, double dt) {
  const double kick = 0.5 * (previous_dt_ + dt);
  const std::size_t n = s.size();
  if (density_.enabled) {
    parallel_for_particles(n, [&](std::size_t i) {
      s.rho_half[i] = integrated_density(s, i, s.rho_half[i] + kick * s.drho_dt[i], density_);
      s.rho[i] = integrated_density(s, i, s.rho_half[i] + 0.5 * dt * s.drho_dt[i], density_);
    });
  }
  parallel_for_particles(n, [&](std::size_t i) {
    if (!moves(s, i)) return;
    s.vx_half[i] += kick * s.ax[i];
    s.vy_half[i] += kick * s.ay[i];
    s.x[i] += dt * s.vx_half[i];
    s.y[i] += dt * s.vy_half[i];
    s.vx[i] = s.vx_half[i] + 0.5 * dt * s.ax[i];
    s.vy[i] = s.vy_half[i] + 0.5 * dt * s.ay[i];
  });
  previous_dt_ = dt;
}

void Verlet::enable_fields(ParticleStore& s) const {
  s.enable(OptionalField::acceleration);
  s.enable(OptionalField::density_rate);
}

void Verlet::predict(ParticleStore& s, double dt) {
  const double half = 0.5 * dt;
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (!moves(s, i)) return;
    s.x[i] += half * s.vx[i];
    s.y[i] += half * s.vy[i];
  });
}

void Verlet::before_forces(ParticleStore& s, double dt) { drift_density_half(s, dt); }

void Verlet::correct(ParticleStore& s, double dt) {
  const double half = 0.5 * dt;
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (!moves(s, i)) return;
    s.vx[i] += dt * s.ax[i];
    s.vy[i] += dt * s.ay[i];
    s.x[i] += half * s.vx[i];
    s.y[i] += half * s.vy[i];
  });
}

void Verlet::after_kick(ParticleStore& s, double dt) { drift_density_half(s, dt); }

// Either half of the density drift: the rate was just evaluated with the velocity of this half.
void Verlet::drift_density_half(ParticleStore& s, double dt) const {
  if (!density_.enabled) return;
  const double half = 0.5 * dt;
  parallel_for_particles(s.size(), [&](std::size_t i) {
    s.rho[i] = integrated_density(s, i, s.rho[i] + half * s.drho_dt[i], density_);
  });
}

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, DensityIntegration density) {
  switch (kind) {
    case IntegratorKind::leapfrog: return std::make_unique<Leapfrog>(density);
    case IntegratorKind::verlet: return std::make_unique<Verlet>(density);
  }
  throw std::invalid_argument("unknown integrator");
}

IntegratorKind parse_integrator(std::string_view name) {
  if (name == "leapfrog") return IntegratorKind::leapfrog;
  if (name == "verlet") return IntegratorKind::verlet;
  throw std::invalid_argument("unknown integrator '" + std::string(name) + "' (choose verlet or leapfrog)");
}

std::string_view to_string(IntegratorKind kind) { return kind == IntegratorKind::leapfrog ? "leapfrog" : "verlet"; }

}  // namespace sph
