#include "sph/diagnostics/flow_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

namespace {
bool inside(const TankInterior& t, double x, double y) {
  return x >= t.interior.x0 && x <= t.interior.x1 && y >= t.interior.y0 && (!t.closed_top || y <= t.interior.y1);
}
}  // namespace

FlowDiagnostics measure_flow(const ParticleStore& s, const NeighbourList& list, double rho0, double gravity_x,
                             double gravity_y, double dp, const std::vector<TankInterior>& tanks) {
  FlowDiagnostics d;
  double min_r2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    ++d.fluid_particles;
    d.mass += s.m[i];
    d.kinetic_energy += 0.5 * s.m[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
    d.potential_energy -= s.m[i] * (gravity_x * s.x[i] + gravity_y * s.y[i]);
    d.max_density_error = std::max(d.max_density_error, std::abs(s.rho[i] / rho0 - 1.0));
    if (!tanks.empty() && std::none_of(tanks.begin(), tanks.end(), [&](const TankInterior& t) { return inside(t, s.x[i], s.y[i]); }))
      ++d.wall_penetrations;
    if (i < list.size())
      for (const std::uint32_t j : list.of(i)) {
        const double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
        min_r2 = std::min(min_r2, dx * dx + dy * dy);
      }
  }
  d.min_pair_distance_over_dp = std::isfinite(min_r2) ? std::sqrt(min_r2) / dp : std::numeric_limits<double>::quiet_NaN();
  return d;
}

}  // namespace sph
