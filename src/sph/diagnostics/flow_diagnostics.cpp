#include "sph/diagnostics/flow_diagnostics.hpp"

#include <algorithm>
#include <cmath>

#include "sph/diagnostics/enclosed_voids.hpp"

namespace sph {

namespace {

// Inside the tank, or above an open tank's walls (a splash over them): not behind a wall.
bool clear_of_walls(const TankInterior& t, double x, double y) {
  const Rectangle& r = t.interior;
  return (x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1) || (!t.closed_top && y > r.y1);
}

ParticleAt particle_at(const ParticleStore& s, std::size_t i) { return {s.id[i], s.x[i], s.y[i]}; }

}  // namespace

FlowDiagnostics measure_flow(const ParticleStore& s, const NeighbourList& list, const FlowMeasureOptions& o) {
  FlowDiagnostics d;
  const double rho0 = o.rho0;
  auto separation = [&](std::size_t i, std::size_t j, double& dx, double& dy) {
    dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
    if (o.periodicity.lx > 0.0) dx = minimum_image(dx, o.periodicity.lx);
    if (o.periodicity.ly > 0.0) dy = minimum_image(dy, o.periodicity.ly);
  };
  const VoidMap voids = find_enclosed_voids(s, rho0, o.void_gap, o.periodicity, o.x_origin, o.y_origin);
  const double support = kernel_support(o.kernel);

  long double mass = 0.0;  // summed wider, so that the mass balance closes to the last digit
  double min_ratio = std::numeric_limits<double>::infinity();
  std::size_t clumped = 0, interior = 0, at_void = 0;
  double sum_density_error = 0.0, noise2 = 0.0;
  double worst_noise = -1.0, max_speed2 = -1.0;
  // The kernel sums of the full-support fluid, streamed (nothing kept by particle): their mean and
  // spread by Welford's update (stable, and the sums are all near 1), and the two extremes, one of
  // which is the farthest from the mean.
  std::size_t kernel_sums = 0;
  double kernel_sum_mean = 0.0, kernel_sum_m2 = 0.0;
  double lowest_kernel_sum = std::numeric_limits<double>::infinity(), highest_kernel_sum = -lowest_kernel_sum;
  ParticleAt lowest_kernel_sum_at, highest_kernel_sum_at;
  std::visit(
      [&](const auto& kernel) {
        for (std::size_t i = 0; i < s.size(); ++i) {
          if (s.kind[i] != ParticleKind::fluid) continue;
          ++d.fluid_particles;
          mass += s.m[i];
          const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
          d.kinetic_energy += 0.5 * s.m[i] * v2;
          d.potential_energy -= s.m[i] * (o.gravity_x * s.x[i] + o.gravity_y * s.y[i]);
          if (v2 > max_speed2) max_speed2 = v2, d.fastest = particle_at(s, i);
          const double density_error = std::abs(s.rho[i] / rho0 - 1.0);
          if (density_error > d.max_density_error || !d.worst_density.known())
            d.max_density_error = density_error, d.worst_density = particle_at(s, i);
          sum_density_error += density_error;
          const bool out_of_tanks =
              !o.tanks.empty() &&
              std::none_of(o.tanks.begin(), o.tanks.end(), [&](const TankInterior& t) { return clear_of_walls(t, s.x[i], s.y[i]); });
          const bool in_a_solid =
              std::any_of(o.solids.begin(), o.solids.end(), [&](const Shape& solid) { return contains(solid, {s.x[i], s.y[i]}); });
          if (out_of_tanks || in_a_solid) {
            if (d.wall_penetrations++ == 0) d.penetrating = particle_at(s, i);
          }
          if (!voids.borders_outside[i]) {
            ++interior;
            if (voids.borders_void[i]) ++at_void;
          }
          if (i >= list.size()) continue;

          // The nearest neighbour against the pair's spacing; the kernel sum; the Shepard mean.
          const double s_i = particle_spacing(s.m[i], rho0);
          double nearest = std::numeric_limits<double>::infinity();
          double w_sum = s.m[i] / s.rho[i] * kernel.W(0.0, s.h[i]);
          double shepard_w = w_sum, shepard_rho = w_sum * s.rho[i];
          for (const std::uint32_t j : list.of(i)) {
            double dx, dy;
            separation(i, j, dx, dy);
            const double r = std::sqrt(dx * dx + dy * dy);
            nearest = std::min(nearest, r / (0.5 * (s_i + particle_spacing(s.m[j], rho0))));
            const double w = s.m[j] / s.rho[j] * kernel.W(r, 0.5 * (s.h[i] + s.h[j]));
            w_sum += w;
            if (s.kind[j] == ParticleKind::fluid) shepard_w += w, shepard_rho += w * s.rho[j];
          }
          if (nearest < o.clump_distance) ++clumped;
          if (nearest < min_ratio) min_ratio = nearest, d.closest = particle_at(s, i);
          const double deviation = (s.rho[i] - shepard_rho / shepard_w) / rho0;
          noise2 += deviation * deviation;
          if (std::abs(deviation) > worst_noise) worst_noise = std::abs(deviation), d.density_outlier = particle_at(s, i);
          // Full support: the outside begins about gap/2 spacings past the last particles, whose
          // volumes reach half a spacing; the chamfer depth overestimates by up to 8 %.
          if (voids.depth[i] >= 1.1 * support * s.h[i] + (0.5 * o.void_gap + 0.5) * s_i) {
            const double before = w_sum - kernel_sum_mean;
            kernel_sum_mean += before / static_cast<double>(++kernel_sums);
            kernel_sum_m2 += before * (w_sum - kernel_sum_mean);
            if (w_sum < lowest_kernel_sum) lowest_kernel_sum = w_sum, lowest_kernel_sum_at = particle_at(s, i);
            if (w_sum > highest_kernel_sum) highest_kernel_sum = w_sum, highest_kernel_sum_at = particle_at(s, i);
          }
        }
      },
      o.kernel);

  d.mass = static_cast<double>(mass);
  if (d.fluid_particles == 0) return d;
  const double fluid = static_cast<double>(d.fluid_particles);
  d.mean_density_error = sum_density_error / fluid;
  d.max_speed = std::sqrt(max_speed2);
  d.min_pair_distance_over_dp = std::isfinite(min_ratio) ? min_ratio : std::numeric_limits<double>::quiet_NaN();
  d.clumped_fraction = static_cast<double>(clumped) / fluid;
  d.void_fraction = interior > 0 ? static_cast<double>(at_void) / static_cast<double>(interior) : 0.0;
  d.voids = voids.void_regions;
  if (voids.void_regions > 0) d.at_void = particle_at(s, voids.largest_void_particle);
  d.density_noise = std::sqrt(noise2 / fluid);
  if (kernel_sums > 0) {
    d.kernel_sum_spread = std::sqrt(kernel_sum_m2 / static_cast<double>(kernel_sums));
    d.kernel_sum_outlier = highest_kernel_sum - kernel_sum_mean >= kernel_sum_mean - lowest_kernel_sum
                               ? highest_kernel_sum_at
                               : lowest_kernel_sum_at;
  }
  return d;
}

}  // namespace sph
