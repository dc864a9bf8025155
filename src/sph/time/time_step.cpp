#include "sph/particles/parallel.hpp"
#include "sph/time/time_step.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

std::string_view to_string(TimeStepLimit limit) {
  switch (limit) {
    case TimeStepLimit::fixed: return "fixed";
    case TimeStepLimit::acoustic: return "acoustic";
    case TimeStepLimit::force: return "force";
    case TimeStepLimit::viscous: return "viscous";
    case TimeStepLimit::output: return "output";
  }
  return "?";
}

TimeStepChoice choose_time_step(const ParticleStore& s, const TimeStepOptions& o, const TaitEquationOfState& eos) {
  if (!o.adaptive) return {o.fixed_dt, TimeStepLimit::fixed};
  constexpr double inf = std::numeric_limits<double>::infinity();
  const std::size_t n = s.size();
  const bool has_acceleration = s.enabled(OptionalField::acceleration);
  double acoustic = inf, force2 = inf, h_min = inf;
#pragma omp parallel for reduction(min : acoustic, force2, h_min) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) {
    const double speed = std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
    acoustic = std::min(acoustic, s.h[i] / (eos.sound_speed(s.rho[i]) + speed));
    h_min = std::min(h_min, s.h[i]);
    if (has_acceleration && s.kind[i] == ParticleKind::fluid) {
      const double a = std::sqrt(s.ax[i] * s.ax[i] + s.ay[i] * s.ay[i]);
      if (a > 0.0) force2 = std::min(force2, s.h[i] / a);
    }
  }
  TimeStepChoice choice{o.cfl * acoustic, TimeStepLimit::acoustic};
  const double force = o.cfl * std::sqrt(force2);
  if (force < choice.dt) choice = {force, TimeStepLimit::force};
  const double nu = o.mu / eos.rho0 + o.artificial_viscosity * eos.c0 * h_min / 8.0;
  if (nu > 0.0) {
    const double viscous = 0.125 * h_min * h_min / nu;
    if (viscous < choice.dt) choice = {viscous, TimeStepLimit::viscous};
  }
  return choice;
}

}  // namespace sph
