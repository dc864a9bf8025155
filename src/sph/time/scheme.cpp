#include "sph/time/scheme.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sph/io/archive.hpp"
#include "sph/particles/parallel.hpp"
#include "sph/time/particle_updates.hpp"

namespace sph {

namespace {

using detail::floored_density;
using detail::moves;
using detail::smoothing_length_rate;
using detail::start_half_steps;

void drift(ParticleStore& s, double dt) {
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (!moves(s, i)) return;
    s.x[i] += dt * s.vx[i];
    s.y[i] += dt * s.vy[i];
  });
}

void kick(ParticleStore& s, double dt) {
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (!moves(s, i)) return;
    s.vx[i] += dt * s.ax[i];
    s.vy[i] += dt * s.ay[i];
  });
}

template <bool kSmoothingLength>
void drift_density(ParticleStore& s, double dt, double floor) {
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if constexpr (kSmoothingLength) s.h[i] += dt * smoothing_length_rate(s, i);
    s.rho[i] = floored_density(s, i, s.rho[i] + dt * s.drho_dt[i], floor);
  });
}

// Leapfrog (19) at half steps: v^{n+1/2} = v^{n-1/2} + dt_bar a^n, likewise rho and h.
template <bool kDensity, bool kSmoothingLength>
void leapfrog_kick(ParticleStore& s, double dt_bar, double floor) {
  if constexpr (kDensity) {
    parallel_for_particles(s.size(), [&](std::size_t i) {
      if constexpr (kSmoothingLength) s.h_half[i] += dt_bar * smoothing_length_rate(s, i);
      s.rho_half[i] = floored_density(s, i, s.rho_half[i] + dt_bar * s.drho_dt[i], floor);
    });
  }
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (!moves(s, i)) return;
    s.vx_half[i] += dt_bar * s.ax[i];
    s.vy_half[i] += dt_bar * s.ay[i];
  });
}

void leapfrog_drift(ParticleStore& s, double dt) {
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (!moves(s, i)) return;
    s.x[i] += dt * s.vx_half[i];
    s.y[i] += dt * s.vy_half[i];
  });
}

// The state at t^{n+1} that the next rates see: half a step on from the half step with this
// step's rates (the rates of t^{n+1} are not known yet).
template <bool kDensity, bool kSmoothingLength>
void leapfrog_predict(ParticleStore& s, double dt, double floor) {
  const double half = 0.5 * dt;
  if constexpr (kDensity) {
    parallel_for_particles(s.size(), [&](std::size_t i) {
      if constexpr (kSmoothingLength) s.h[i] = s.h_half[i] + half * smoothing_length_rate(s, i);
      s.rho[i] = floored_density(s, i, s.rho_half[i] + half * s.drho_dt[i], floor);
    });
  }
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (!moves(s, i)) return;
    s.vx[i] = s.vx_half[i] + half * s.ax[i];
    s.vy[i] = s.vy_half[i] + half * s.ay[i];
  });
}

// Runs f<kDensity, kSmoothingLength>() with the flags as compile-time constants.
template <class F>
void with_density_flags(bool density, bool smoothing_length, F&& f) {
  if (density && smoothing_length) return f.template operator()<true, true>();
  if (density) return f.template operator()<true, false>();
  return f.template operator()<false, false>();
}

}  // namespace

std::string_view to_string(PassGroup group) {
  switch (group) {
    case PassGroup::pilot_density: return "pilot_density";
    case PassGroup::smoothing_length: return "smoothing_length";
    case PassGroup::density_filter: return "density_filter";
    case PassGroup::density: return "density";
    case PassGroup::forces: return "forces";
    case PassGroup::density_rate: return "density_rate";
  }
  return "?";
}

std::string stage_name(const Stage& stage) {
  const auto fraction = [&]() -> std::string {
    if (stage.fraction == 1.0) return "";
    if (stage.fraction == 0.5) return " 1/2";
    char text[32];
    std::snprintf(text, sizeof text, " %g", stage.fraction);
    return text;
  };
  switch (stage.kind) {
    case StageKind::drift: return "drift" + fraction();
    case StageKind::kick: return "kick" + fraction();
    case StageKind::drift_density: return "drift_density" + fraction();
    case StageKind::leapfrog_kick: return "leapfrog_kick";
    case StageKind::leapfrog_drift: return "leapfrog_drift";
    case StageKind::leapfrog_predict: return "leapfrog_predict";
    case StageKind::shift: return "shift";
    case StageKind::pilot_search: return "pilot_search";
    case StageKind::search: return "search";
    case StageKind::evaluate: {
      std::string name = "evaluate " + std::string(to_string(stage.group));
      if (stage.interval > 1) name += " every " + std::to_string(stage.interval) + " steps";
      return name;
    }
    case StageKind::change_particles: return "change_particles";
  }
  return "?";
}

IntegratorKind parse_integrator(std::string_view name) {
  if (name == "leapfrog") return IntegratorKind::leapfrog;
  if (name == "verlet") return IntegratorKind::verlet;
  throw std::invalid_argument("unknown integrator '" + std::string(name) + "' (choose verlet or leapfrog)");
}

std::string_view to_string(IntegratorKind kind) { return kind == IntegratorKind::leapfrog ? "leapfrog" : "verlet"; }

Scheme::Scheme(IntegratorKind kind, const SchemeOptions& options) : kind_(kind), options_(options) {
  if (options.integrate_smoothing_length && !options.continuity)
    throw std::invalid_argument("h by (26) integrates the continuity rate: it needs density by continuity");
  stages_ = kind == IntegratorKind::leapfrog ? leapfrog_stages() : verlet_stages();
  append_search(initial_);
  initial_.push_back({StageKind::evaluate, 1.0, PassGroup::density});
  initial_.push_back({StageKind::evaluate, 1.0, PassGroup::forces});
}

void Scheme::append_search(std::vector<Stage>& stages) const {
  if (options_.pilot_density) {
    stages.push_back({StageKind::pilot_search});
    stages.push_back({StageKind::evaluate, 1.0, PassGroup::pilot_density});
  }
  if (options_.smoothing_length_from_state) stages.push_back({StageKind::evaluate, 1.0, PassGroup::smoothing_length});
  stages.push_back({StageKind::search});
}

bool Scheme::evaluates(PassGroup group) const {
  const auto evaluates_it = [&](const Stage& s) { return s.kind == StageKind::evaluate && s.group == group; };
  return std::any_of(stages_.begin(), stages_.end(), evaluates_it) || std::any_of(initial_.begin(), initial_.end(), evaluates_it);
}

void Scheme::enable_fields(ParticleStore& s) const {
  s.enable(OptionalField::acceleration);
  s.enable(OptionalField::density_rate);
  if (kind_ == IntegratorKind::leapfrog) s.enable(OptionalField::staggered);
  if (kind_ == IntegratorKind::leapfrog && options_.integrate_smoothing_length)
    s.enable(OptionalField::staggered_smoothing_length);
  if (kind_ == IntegratorKind::verlet && options_.time_bins) s.enable(OptionalField::step_start);
}

void Scheme::step_in_bins(ParticleStore& s, double t, const BinChoice& bins, std::size_t step, StepServices& services,
                          StepProfile& profile) {
  if (kind_ == IntegratorKind::leapfrog) return leapfrog_in_bins(s, t, bins, step, services, profile);
  verlet_in_bins(s, t, bins, step, services, profile);
}

void Scheme::persist(io::Archive& archive) {
  archive.section("scheme");
  archive(previous_dt_, started_);
  if (archive.loading() && !(std::isfinite(previous_dt_) && previous_dt_ >= 0.0)) archive.refuse("a previous step of " + std::to_string(previous_dt_) + " s");
}

static_assert(StepProfile::density_rate == StepProfile::pilot_density + static_cast<std::size_t>(PassGroup::density_rate),
              "StepProfile lists the pass groups in PassGroup's order");

void Scheme::run(std::span<const Stage> stages, ParticleStore& s, double t, double dt, std::size_t step,
                 StepServices& services, StepProfile& profile) {
  const bool density = options_.continuity, smoothing_length = options_.integrate_smoothing_length;
  const double floor = options_.wall_density_floor;
  double elapsed = 0.0;  // the fraction of dt the drifts have covered, for the boundaries' motion
  const auto boundaries_follow = [&](double fraction) {
    const double t0 = t + elapsed * dt;
    elapsed += fraction;
    services.move_boundaries(t0, t + elapsed * dt);
  };
  const auto integrate = [&](auto&& f) { profile.time(StepProfile::integrate, f); };
  for (const Stage& stage : stages) {
    switch (stage.kind) {
      case StageKind::drift:
        integrate([&] {
          drift(s, stage.fraction * dt);
          boundaries_follow(stage.fraction);
        });
        break;
      case StageKind::kick: integrate([&] { kick(s, stage.fraction * dt); }); break;
      case StageKind::drift_density:
        integrate([&] {
          if (smoothing_length)
            drift_density<true>(s, stage.fraction * dt, floor);
          else
            drift_density<false>(s, stage.fraction * dt, floor);
        });
        break;
      case StageKind::leapfrog_kick:
        integrate([&] {
          if (!started_) start_half_steps(s, smoothing_length);
          started_ = true;
          with_density_flags(density, smoothing_length, [&]<bool kD, bool kH>() {
            leapfrog_kick<kD, kH>(s, 0.5 * (previous_dt_ + dt), floor);
          });
        });
        break;
      case StageKind::leapfrog_drift:
        integrate([&] {
          leapfrog_drift(s, dt);
          boundaries_follow(1.0);
        });
        break;
      case StageKind::leapfrog_predict:
        integrate([&] {
          with_density_flags(density, smoothing_length, [&]<bool kD, bool kH>() { leapfrog_predict<kD, kH>(s, dt, floor); });
          previous_dt_ = dt;
        });
        break;
      case StageKind::shift: profile.time(StepProfile::shift, [&] { services.shift(dt); }); break;
      case StageKind::pilot_search: services.search(true); break;
      case StageKind::search: services.search(false); break;
      case StageKind::evaluate:
        if (stage.interval <= 1 || step % static_cast<std::size_t>(stage.interval) == 0) {
          const auto part = static_cast<StepProfile::Part>(StepProfile::pilot_density + static_cast<std::size_t>(stage.group));
          profile.time(part, [&] { services.evaluate(stage.group); });
        }
        break;
      case StageKind::change_particles: profile.time(StepProfile::change_particles, [&] { services.change_particles(); }); break;
    }
  }
}

}  // namespace sph
