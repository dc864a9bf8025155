#include "sph/geometry/lattice.hpp"

#include <cmath>

namespace sph {

namespace {
// Number of lattice cells of size dp in a length, tolerant of round-off (0.146/0.00365 = 39.9999...).
long cells_in(double length, double dp) { return std::lround(std::floor(length / dp + 1e-9)); }
}  // namespace

std::vector<Point> fill_rectangle(const Rectangle& r, double dp) {
  std::vector<Point> points;
  const long nx = cells_in(r.width(), dp), ny = cells_in(r.height(), dp);
  points.reserve(static_cast<std::size_t>(std::max(0L, nx * ny)));
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i)
      points.push_back({r.x0 + (static_cast<double>(i) + 0.5) * dp, r.y0 + (static_cast<double>(j) + 0.5) * dp});
  return points;
}

std::vector<Point> tank_walls(const Rectangle& interior, double dp, int layers, bool closed_top) {
  const double t = layers * dp;  // wall thickness
  const Rectangle outer{interior.x0 - t, interior.y0 - t, interior.x1 + t, closed_top ? interior.y1 + t : interior.y1};
  std::vector<Point> points;
  for (const Point& p : fill_rectangle(outer, dp)) {
    const bool inside = p.x > interior.x0 && p.x < interior.x1 && p.y > interior.y0 && p.y < interior.y1;
    if (!inside) points.push_back(p);
  }
  return points;
}

}  // namespace sph
