// build_scene: Scene -> particles (and the solver options that refer to them).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "sph/scene/scene.hpp"

namespace sph {

namespace {

double distance_to(const Rectangle& r, Point p) {
  const double dx = std::max({r.x0 - p.x, 0.0, p.x - r.x1});
  const double dy = std::max({r.y0 - p.y, 0.0, p.y - r.y1});
  return std::hypot(dx, dy);
}

std::vector<Point> wall_points(const Wall& w, double dp) {
  if (const auto* tank = std::get_if<TankWalls>(&w.shape)) return tank_walls(tank->interior, dp, w.layers, tank->closed_top);
  if (const auto* seg = std::get_if<SegmentWall>(&w.shape)) return segment_wall(seg->a, seg->b, dp, w.layers);
  return rectangle_solid(std::get<Plate>(w.shape).solid, dp);
}

// A field of the scene that is not finite at a particle is refused before the run, naming the key
// (not, at step 0, a particle id).
double finite(double value, const std::string& owner, const char* key, const std::string& where) {
  if (std::isfinite(value)) return value;
  throw SceneError("'" + owner + "." + key + "' is " + std::to_string(value) + " " + where + ": every initial value must be finite");
}

std::string at(Point p) {
  char text[96];
  std::snprintf(text, sizeof text, "at (%.6g, %.6g)", p.x, p.y);
  return text;
}

}  // namespace

bool region_contains(const FluidRegion& region, Point p) {
  return contains(region.shape, p) &&
         std::none_of(region.except.begin(), region.except.end(), [&](const Shape& hole) { return contains(hole, p); });
}

std::vector<Point> fill_region(const FluidRegion& region, double dp) {
  std::vector<Point> points = fill_shape(region.shape, dp, region.lattice);
  std::erase_if(points, [&](Point p) { return !region_contains(region, p); });
  if (region.jitter > 0.0) {
    // The same offsets on every platform: 53 bits of mt19937_64 to [-1, 1), not a std distribution.
    std::mt19937_64 rng(12345);
    auto offset = [&] { return region.jitter * dp * (static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0); };
    for (Point& p : points) p.x += offset(), p.y += offset();
  }
  return points;
}

BuiltScene build_scene(const Scene& scene) {
  BuiltScene built{ParticleStore{}, scene.solver};
  const SolverOptions& o = scene.solver;
  const double dp = scene.dp, h = scene.h_over_dp * dp;
  const double g = std::hypot(o.gravity_x, o.gravity_y);
  std::vector<Particle> particles;

  // Hydrostatic pressure below a free surface, p = rho0 |g| (surface - y).
  auto hydrostatic = [&](Point p, double surface_y) {
    return surface_y > p.y ? o.eos.rho0 * g * (surface_y - p.y) : 0.0;
  };

  for (const FluidRegion& f : scene.fluids) {
    // A particle carries the fluid of its lattice cell at the reference density.
    const double mass = o.eos.rho0 * lattice_cell_area(dp, f.lattice);
    for (const Point& p : fill_region(f, dp)) {
      double pressure = 0.0;
      if (f.pressure == InitialPressure::hydrostatic) pressure = hydrostatic(p, f.surface_y);
      if (f.pressure == InitialPressure::field) pressure = finite((*f.pressure_field)({p.x, p.y}), f.name, "pressure", at(p));
      pressure += o.eos.background;  // the scene's pressures are relative to the background
      const double rho = finite(o.eos.density(pressure), f.name, "pressure", at(p));  // below the EOS's -B: no density
      particles.push_back(Particle{p.x, p.y, finite(f.vx({p.x, p.y}), f.name, "velocity", at(p)),
                                   finite(f.vy({p.x, p.y}), f.name, "velocity", at(p)), rho, pressure, mass, h,
                                   ParticleKind::fluid, 0});
    }
  }

  // A wall or outflow-layer particle within the kernel's reach of a hydrostatic region starts at
  // that region's pressure for its depth, so that they start in equilibrium; others at rho0.
  const double reach = kernel_support(o.kernel) * h;
  const double wall_mass = o.eos.rho0 * dp * dp;
  const auto initial_pressure = [&](Point p) {
    double pressure = 0.0;
    for (const FluidRegion& f : scene.fluids)
      if (f.pressure == InitialPressure::hydrostatic && distance_to(bounding_box(f.shape), p) < reach)
        pressure = std::max(pressure, hydrostatic(p, f.surface_y));
    return pressure + o.eos.background;
  };
  for (const Wall& w : scene.walls) {
    const std::uint64_t first_id = particles.size();
    const double vx = w.velocity ? finite(w.velocity->first({0.0}), w.name, "velocity", "at t = 0") : 0.0;
    const double vy = w.velocity ? finite(w.velocity->second({0.0}), w.name, "velocity", "at t = 0") : 0.0;
    for (const Point& p : wall_points(w, dp)) {
      const double pressure = initial_pressure(p);
      particles.push_back(Particle{p.x, p.y, vx, vy, o.eos.density(pressure), pressure, wall_mass, h, ParticleKind::wall, 0});
      built.solver.domain.walls_top = std::max(built.solver.domain.walls_top, p.y);
    }
    if (w.velocity) {
      const auto law = *w.velocity;
      built.solver.wall_motions.push_back(
          {first_id, particles.size(), [law](double t) { return std::array<double, 2>{law.first({t}), law.second({t})}; }});
    }
  }
  for (const Outlet& outlet : scene.outlets) {
    const OutletOptions& options = built.solver.outlets.emplace_back(OutletOptions{outlet.region, outlet.velocity, outlet.ramp});
    if (!outlet.velocity) continue;
    const auto [vx, vy] = options.velocity_at(0.0);
    for (const Point& p : fill_rectangle(outlet.region, dp)) {
      const double pressure = initial_pressure(p);
      particles.push_back(Particle{p.x, p.y, vx, vy, o.eos.density(pressure), pressure, wall_mass, h, ParticleKind::outlet, 0});
    }
  }

  for (const Opening& opening : scene.openings) {
    OpeningOptions& options = built.solver.openings.emplace_back();
    options.name = opening.name;
    options.kind = opening.kind;
    options.region = opening.region;
    options.flow = opening.flow;
    if (opening.velocity) {
      const auto law = *opening.velocity;
      options.velocity = [law](double x, double y, double t) { return std::array<double, 2>{law.first({x, y, t}), law.second({x, y, t})}; };
    }
    if (opening.pressure) {
      const Expression law = *opening.pressure;
      options.pressure = [law](double x, double y, double t) { return law({x, y, t}); };
    }
    for (const Point& p : fill_rectangle(opening.region, dp)) {
      const auto [vx, vy] = options.velocity ? options.velocity(p.x, p.y, 0.0) : std::array<double, 2>{0.0, 0.0};
      const double pressure = options.pressure ? options.pressure(p.x, p.y, 0.0) + o.eos.background : initial_pressure(p);
      particles.push_back(Particle{p.x, p.y, finite(vx, opening.name, "velocity", at(p)), finite(vy, opening.name, "velocity", at(p)),
                                   finite(o.eos.density(pressure), opening.name, "pressure", at(p)), pressure, wall_mass, h,
                                   ParticleKind::buffer, 0});
    }
  }

  built.particles.add(particles);  // ids follow the order above, from 0
  return built;
}

}  // namespace sph
