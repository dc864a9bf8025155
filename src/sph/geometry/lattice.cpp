#include "sph/geometry/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sph {

namespace {
// Number of lattice cells of size dp in a length, tolerant of round-off (0.146/0.00365 = 39.9999...).
long cells_in(double length, double dp) { return std::lround(std::floor(length / dp + 1e-9)); }

double row_spacing(double dp, Lattice lattice) {
  return lattice == Lattice::square ? dp : dp * std::numbers::sqrt3 / 2.0;
}

// The lattice points of `box` (every row and point whose centre is inside it, part cells included)
// that are inside `shape`.
template <class S>
std::vector<Point> fill_inside(const S& shape, const Rectangle& box, double dp, Lattice lattice) {
  const double dy = row_spacing(dp, lattice);
  const double odd_row_shift = lattice == Lattice::hexagonal ? dp / 2.0 : 0.0;
  std::vector<Point> points;
  for (long j = 0;; ++j) {
    const double y = box.y0 + (static_cast<double>(j) + 0.5) * dy;
    if (y >= box.y1) break;
    const double x_first = box.x0 + 0.5 * dp + (j % 2 == 1 ? odd_row_shift : 0.0);
    for (long i = 0;; ++i) {
      const Point p{x_first + static_cast<double>(i) * dp, y};
      if (p.x >= box.x1) break;
      if (contains(shape, p)) points.push_back(p);
    }
  }
  return points;
}

}  // namespace

double lattice_cell_area(double dp, Lattice lattice) { return dp * row_spacing(dp, lattice); }

std::vector<Point> fill_rectangle(const Rectangle& r, double dp) {
  std::vector<Point> points;
  const long nx = cells_in(r.width(), dp), ny = cells_in(r.height(), dp);
  points.reserve(static_cast<std::size_t>(std::max(0L, nx * ny)));
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i)
      points.push_back({r.x0 + (static_cast<double>(i) + 0.5) * dp, r.y0 + (static_cast<double>(j) + 0.5) * dp});
  return points;
}

std::vector<Point> fill_shape(const Shape& shape, double dp, Lattice lattice) {
  // A rectangle keeps whole cells, as scenes built from rectangles always have; the generic rule
  // below would also keep a last column of part cells when the width is not a multiple of dp.
  if (const auto* r = std::get_if<Rectangle>(&shape); r && lattice == Lattice::square) return fill_rectangle(*r, dp);
  const Rectangle box = bounding_box(shape);
  return std::visit([&](const auto& s) { return fill_inside(s, box, dp, lattice); }, shape);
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

std::vector<Point> segment_wall(Point a, Point b, double dp, int layers) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const long n = std::max(1L, std::lround(length / dp));
  const double tx = (b.x - a.x) / length, ty = (b.y - a.y) / length;
  const double nx = ty, ny = -tx;  // unit normal to the right of a -> b, into the wall
  const double spacing = length / static_cast<double>(n);
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(n * std::max(0, layers)));
  for (int k = 0; k < layers; ++k) {
    const double depth = (k + 0.5) * dp;
    for (long i = 0; i < n; ++i) {
      const double along = (static_cast<double>(i) + 0.5) * spacing;
      points.push_back({a.x + along * tx + depth * nx, a.y + along * ty + depth * ny});
    }
  }
  return points;
}

Polygon segment_wall_region(Point a, Point b, double dp, int layers) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const double thickness = layers * dp;
  const double dx = thickness * (b.y - a.y) / length, dy = -thickness * (b.x - a.x) / length;  // into the wall
  return Polygon{{a, {a.x + dx, a.y + dy}, {b.x + dx, b.y + dy}, b}};
}

std::vector<Point> rectangle_solid(const Rectangle& plate, double dp) { return fill_rectangle(plate, dp); }

bool shapes_overlap(const Shape& a, const Shape& b, double dp) {
  const Rectangle box_a = bounding_box(a), box_b = bounding_box(b);
  const bool boxes_apart = box_a.x1 <= box_b.x0 || box_b.x1 <= box_a.x0 || box_a.y1 <= box_b.y0 || box_b.y1 <= box_a.y0;
  if (boxes_apart) return false;
  const auto has_point_inside = [dp](const Shape& filled, const Shape& other) {
    for (const Point& p : fill_shape(filled, dp, Lattice::square))
      if (contains(other, p)) return true;
    return false;
  };
  return has_point_inside(a, b) || has_point_inside(b, a);
}

}  // namespace sph
