#include "sph/geometry/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace sph {

namespace {

// Twice the signed area of the triangle (a, b, c): > 0 when c is to the left of a -> b.
double orientation(Point a, Point b, Point c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// Whether p, known to be on the line through a and b, lies on the segment between them.
bool within_segment(Point a, Point b, Point p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool on_segment(Point a, Point b, Point p) { return orientation(a, b, p) == 0.0 && within_segment(a, b, p); }

// Whether the closed segments [a, b] and [c, d] have a point in common (crossing, touching or
// overlapping along a line).
bool segments_meet(Point a, Point b, Point c, Point d) {
  const double c_side = orientation(a, b, c), d_side = orientation(a, b, d);
  const double a_side = orientation(c, d, a), b_side = orientation(c, d, b);
  if (((c_side > 0 && d_side < 0) || (c_side < 0 && d_side > 0)) &&
      ((a_side > 0 && b_side < 0) || (a_side < 0 && b_side > 0)))
    return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

// Shoelace sum: twice the signed area, > 0 for anticlockwise vertices.
double signed_double_area(const std::vector<Point>& v) {
  double sum = 0.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Point& p = v[i];
    const Point& q = v[(i + 1) % n];
    sum += p.x * q.y - q.x * p.y;
  }
  return sum;
}

Rectangle polygon_box(const std::vector<Point>& v) {
  Rectangle box{v.front().x, v.front().y, v.front().x, v.front().y};
  for (const Point& p : v) {
    box.x0 = std::min(box.x0, p.x);
    box.y0 = std::min(box.y0, p.y);
    box.x1 = std::max(box.x1, p.x);
    box.y1 = std::max(box.y1, p.y);
  }
  return box;
}

std::string text(Point p) {
  std::ostringstream s;
  s << '(' << p.x << ", " << p.y << ')';
  return s.str();
}

std::string text(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

std::string vertex_text(const std::vector<Point>& v, std::size_t i) { return std::to_string(i) + " " + text(v[i]); }

std::string polygon_problem(const std::vector<Point>& v) {
  const std::size_t n = v.size();
  if (n < 3) return "polygon needs at least 3 vertices, got " + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    if (v[i].x == v[next].x && v[i].y == v[next].y)
      return "polygon vertices " + vertex_text(v, i) + " and " + vertex_text(v, next) +
             " are the same point (the closing edge is implied: do not repeat the first vertex)";
  }
  // Edges i (v[i] -> v[i+1]) and j that share no vertex must not meet.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_meet(v[i], v[i + 1], v[j], v[(j + 1) % n]))
        return "polygon edges " + vertex_text(v, i) + " - " + vertex_text(v, i + 1) + " and " + vertex_text(v, j) +
               " - " + vertex_text(v, (j + 1) % n) + " cross or touch: the polygon must not cross itself";
    }
  // Relative to the extent, so that collinear vertices are caught despite round-off.
  const Rectangle box = polygon_box(v);
  const double extent = std::max(box.width(), box.height());
  if (std::abs(signed_double_area(v)) <= 1e-12 * extent * extent) return "polygon has zero area";
  return {};
}

}  // namespace

bool contains(const Rectangle& r, Point p) { return p.x > r.x0 && p.x < r.x1 && p.y > r.y0 && p.y < r.y1; }

bool contains(const Circle& c, Point p) {
  const double dx = p.x - c.centre.x, dy = p.y - c.centre.y;
  return dx * dx + dy * dy < c.radius * c.radius;
}

bool contains(const Ellipse& e, Point p) {
  const double dx = p.x - e.centre.x, dy = p.y - e.centre.y;
  const double cos_a = std::cos(e.angle), sin_a = std::sin(e.angle);
  const double u = (cos_a * dx + sin_a * dy) / e.a;   // along the a axis
  const double v = (-sin_a * dx + cos_a * dy) / e.b;  // along the b axis
  return u * u + v * v < 1.0;
}

bool contains(const Polygon& polygon, Point p) {
  const std::vector<Point>& v = polygon.vertices;
  bool inside = false;
  for (std::size_t i = 0, n = v.size(), j = n - 1; i < n; j = i++) {
    const Point& a = v[j];
    const Point& b = v[i];
    if (on_segment(a, b, p)) return false;
    // Crossings of the ray from p towards +x; the half-open test counts a vertex on the ray once.
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

bool contains(const Shape& shape, Point p) {
  return std::visit([p](const auto& s) { return contains(s, p); }, shape);
}

Rectangle bounding_box(const Shape& shape) {
  struct Box {
    Rectangle operator()(const Rectangle& r) const { return r; }
    Rectangle operator()(const Circle& c) const {
      return {c.centre.x - c.radius, c.centre.y - c.radius, c.centre.x + c.radius, c.centre.y + c.radius};
    }
    // Half-extents of the rotated ellipse: the support function in the x and y directions.
    Rectangle operator()(const Ellipse& e) const {
      const double cos_a = std::cos(e.angle), sin_a = std::sin(e.angle);
      const double hx = std::hypot(e.a * cos_a, e.b * sin_a), hy = std::hypot(e.a * sin_a, e.b * cos_a);
      return {e.centre.x - hx, e.centre.y - hy, e.centre.x + hx, e.centre.y + hy};
    }
    Rectangle operator()(const Polygon& p) const { return polygon_box(p.vertices); }
  };
  return std::visit(Box{}, shape);
}

double area(const Shape& shape) {
  struct Area {
    double operator()(const Rectangle& r) const { return r.width() * r.height(); }
    double operator()(const Circle& c) const { return std::numbers::pi * c.radius * c.radius; }
    double operator()(const Ellipse& e) const { return std::numbers::pi * e.a * e.b; }
    double operator()(const Polygon& p) const { return 0.5 * std::abs(signed_double_area(p.vertices)); }
  };
  return std::visit(Area{}, shape);
}

std::string_view shape_name(const Shape& shape) {
  struct Name {
    std::string_view operator()(const Rectangle&) const { return "rectangle"; }
    std::string_view operator()(const Circle&) const { return "circle"; }
    std::string_view operator()(const Ellipse&) const { return "ellipse"; }
    std::string_view operator()(const Polygon&) const { return "polygon"; }
  };
  return std::visit(Name{}, shape);
}

std::string shape_problem(const Shape& shape) {
  struct Problem {
    std::string operator()(const Rectangle& r) const {
      if (r.x1 > r.x0 && r.y1 > r.y0) return {};
      return "rectangle needs x1 > x0 and y1 > y0, got [" + text(r.x0) + ", " + text(r.y0) + ", " + text(r.x1) +
             ", " + text(r.y1) + "]";
    }
    std::string operator()(const Circle& c) const {
      return c.radius > 0.0 ? std::string() : "circle radius must be > 0, got " + text(c.radius);
    }
    std::string operator()(const Ellipse& e) const {
      return e.a > 0.0 && e.b > 0.0 ? std::string()
                                    : "ellipse semi-axes must be > 0, got a = " + text(e.a) + ", b = " + text(e.b);
    }
    std::string operator()(const Polygon& p) const { return polygon_problem(p.vertices); }
  };
  return std::visit(Problem{}, shape);
}

}  // namespace sph
