// build_particles: Scene -> ParticleStore.
#include <algorithm>
#include <cmath>

#include "sph/scene/scene.hpp"

namespace sph {

namespace {

double distance_to(const Rectangle& r, Point p) {
  const double dx = std::max({r.x0 - p.x, 0.0, p.x - r.x1});
  const double dy = std::max({r.y0 - p.y, 0.0, p.y - r.y1});
  return std::hypot(dx, dy);
}

}  // namespace

ParticleStore build_particles(const Scene& scene) {
  const SolverOptions& o = scene.solver;
  const double dp = scene.dp, h = scene.h_over_dp * dp;
  const double mass = o.eos.rho0 * dp * dp;
  const double g = std::hypot(o.gravity_x, o.gravity_y);
  std::vector<Particle> particles;

  // Hydrostatic pressure below a region's free surface (its top), p = rho0 |g| (y1 - y).
  auto at_rest = [&](Point p, double surface_y, ParticleKind kind, double vx, double vy) {
    const double pressure = surface_y > p.y ? o.eos.rho0 * g * (surface_y - p.y) : 0.0;
    return Particle{p.x, p.y, vx, vy, o.eos.density(pressure), pressure, mass, h, kind, 0};
  };

  for (const FluidRegion& f : scene.fluids) {
    const double surface = f.pressure == InitialPressure::hydrostatic ? f.shape.y1 : -std::numeric_limits<double>::infinity();
    for (const Point& p : fill_rectangle(f.shape, dp)) particles.push_back(at_rest(p, surface, ParticleKind::fluid, f.vx, f.vy));
  }

  // A wall particle within the kernel's reach of a hydrostatic region starts with that region's
  // pressure at its depth, so walls and fluid start in equilibrium; other wall particles at rho0.
  const double reach = kernel_support(o.kernel) * h;
  for (const TankWall& w : scene.walls) {
    for (const Point& p : tank_walls(w.interior, dp, w.layers, w.closed_top)) {
      double surface = -std::numeric_limits<double>::infinity();
      for (const FluidRegion& f : scene.fluids)
        if (f.pressure == InitialPressure::hydrostatic && distance_to(f.shape, p) < reach)
          surface = std::max(surface, f.shape.y1);
      particles.push_back(at_rest(p, surface, ParticleKind::wall, 0.0, 0.0));
    }
  }

  ParticleStore store;
  store.add(particles);
  return store;
}

}  // namespace sph
