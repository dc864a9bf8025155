// Shapes, their checks, lattice fills and walls. Fill counts are checked against the shape's
// area over the lattice cell area; the lattice error is a boundary effect, so its tolerance is
// stated in perimeters' worth of points (perimeter / dp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "sph/geometry/lattice.hpp"

namespace sph {
namespace {

constexpr double pi = std::numbers::pi;

// An L: the unit square at (1, 1) cut out of the 2 x 2 square at the origin. Area 3.
Polygon l_shape(bool clockwise) {
  Polygon l{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  if (clockwise) std::reverse(l.vertices.begin(), l.vertices.end());
  return l;
}

double perimeter(const Polygon& p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    const Point a = p.vertices[i], b = p.vertices[(i + 1) % p.vertices.size()];
    sum += std::hypot(b.x - a.x, b.y - a.y);
  }
  return sum;
}

double perimeter(const Ellipse& e) {  // Ramanujan's approximation, ample for a tolerance
  return pi * (3 * (e.a + e.b) - std::sqrt((3 * e.a + e.b) * (e.a + 3 * e.b)));
}

TEST(Shapes, RectangleIsOpen) {
  const Rectangle r{0, 0, 2, 1};
  EXPECT_TRUE(contains(r, {1, 0.5}));
  EXPECT_FALSE(contains(r, {3, 0.5}));
  EXPECT_FALSE(contains(r, {2, 0.5}));  // on the edge
  EXPECT_FALSE(contains(r, {0, 0}));    // on a corner
}

TEST(Shapes, CircleIsOpen) {
  const Circle c{{1, 2}, 0.5};
  EXPECT_TRUE(contains(c, {1, 2}));
  EXPECT_TRUE(contains(c, {1.3, 2.3}));
  EXPECT_FALSE(contains(c, {1.4, 2.4}));
  EXPECT_FALSE(contains(c, {1.5, 2}));  // on the circle
}

TEST(Shapes, RotatedEllipse) {
  // Major axis along the diagonal y = x.
  const Ellipse e{{0, 0}, 2, 0.5, pi / 4};
  EXPECT_TRUE(contains(e, {1.2, 1.2}));     // 1.70 along the major axis
  EXPECT_FALSE(contains(e, {1.2, -1.2}));   // 1.70 along the minor axis
  EXPECT_TRUE(contains(e, {0.3, -0.3}));    // 0.42 along the minor axis
  EXPECT_FALSE(contains(e, {1, 0}));        // inside the same ellipse unrotated
  EXPECT_TRUE(contains(Ellipse{{0, 0}, 2, 0.5, 0.0}, {1, 0}));
  EXPECT_FALSE(contains(Ellipse{{0, 0}, 2, 0.5, 0.0}, {2, 0}));  // on the vertex
}

TEST(Shapes, ConcavePolygonEitherOrientation) {
  for (const bool clockwise : {false, true}) {
    const Polygon l = l_shape(clockwise);
    EXPECT_TRUE(contains(l, {0.5, 0.5}));
    EXPECT_TRUE(contains(l, {1.5, 0.5}));
    EXPECT_TRUE(contains(l, {0.5, 1.5}));
    EXPECT_TRUE(contains(l, {0.5, 1.0}));   // the ray to +x runs along the edge (1,1)-(2,1)
    EXPECT_FALSE(contains(l, {1.5, 1.5}));  // the cut-out corner
    EXPECT_FALSE(contains(l, {3, 0.5}));
    EXPECT_FALSE(contains(l, {-0.1, 1}));
    EXPECT_FALSE(contains(l, {1, 1.5}));    // on the inner edge
    EXPECT_FALSE(contains(l, {2, 0.5}));    // on an outer edge
    EXPECT_FALSE(contains(l, {1, 1}));      // on the reflex vertex
    EXPECT_FALSE(contains(l, {0, 2}));      // on a vertex
    EXPECT_TRUE(contains(Shape{l}, {0.5, 0.5}));
  }
}

TEST(Shapes, BoundingBoxes) {
  const auto expect_box = [](const Shape& s, Rectangle want) {
    const Rectangle got = bounding_box(s);
    EXPECT_NEAR(got.x0, want.x0, 1e-12) << shape_name(s);
    EXPECT_NEAR(got.y0, want.y0, 1e-12) << shape_name(s);
    EXPECT_NEAR(got.x1, want.x1, 1e-12) << shape_name(s);
    EXPECT_NEAR(got.y1, want.y1, 1e-12) << shape_name(s);
  };
  expect_box(Rectangle{1, 2, 3, 4}, {1, 2, 3, 4});
  expect_box(Circle{{1, 2}, 0.5}, {0.5, 1.5, 1.5, 2.5});
  expect_box(Ellipse{{1, 2}, 2, 1, pi / 2}, {0, 0, 2, 4});
  const double h = std::sqrt((4.0 + 1.0) / 2.0);  // half-width of a 2 x 1 ellipse at 45 degrees
  expect_box(Ellipse{{0, 0}, 2, 1, pi / 4}, {-h, -h, h, h});
  expect_box(l_shape(true), {0, 0, 2, 2});
}

TEST(Shapes, AreasAndNames) {
  EXPECT_DOUBLE_EQ(area(Rectangle{1, 2, 3, 5}), 6.0);
  EXPECT_DOUBLE_EQ(area(Circle{{0, 0}, 2}), 4 * pi);
  EXPECT_DOUBLE_EQ(area(Ellipse{{0, 0}, 2, 0.5, 1.0}), pi);
  EXPECT_DOUBLE_EQ(area(l_shape(false)), 3.0);
  EXPECT_DOUBLE_EQ(area(l_shape(true)), 3.0);
  EXPECT_EQ(shape_name(Rectangle{0, 0, 1, 1}), "rectangle");
  EXPECT_EQ(shape_name(Circle{{0, 0}, 1}), "circle");
  EXPECT_EQ(shape_name(Ellipse{{0, 0}, 1, 1}), "ellipse");
  EXPECT_EQ(shape_name(l_shape(false)), "polygon");
}

TEST(ShapeProblem, AcceptsValidShapes) {
  EXPECT_EQ(shape_problem(Rectangle{0, 0, 1, 1}), "");
  EXPECT_EQ(shape_problem(Circle{{0, 0}, 1}), "");
  EXPECT_EQ(shape_problem(Ellipse{{0, 0}, 1, 2, 0.3}), "");
  EXPECT_EQ(shape_problem(l_shape(false)), "");
  EXPECT_EQ(shape_problem(l_shape(true)), "");
  EXPECT_EQ(shape_problem(Polygon{{{0, 0}, {1, 0}, {0, 1}}}), "");
}

TEST(ShapeProblem, RefusesDegenerateShapes) {
  EXPECT_NE(shape_problem(Rectangle{0, 0, 0, 1}), "");
  EXPECT_NE(shape_problem(Rectangle{0, 1, 1, 0}), "");
  EXPECT_NE(shape_problem(Circle{{0, 0}, 0}), "");
  EXPECT_NE(shape_problem(Circle{{0, 0}, -1}), "");
  EXPECT_NE(shape_problem(Ellipse{{0, 0}, 1, 0}), "");
  EXPECT_NE(shape_problem(Ellipse{{0, 0}, -1, 1}), "");
  EXPECT_NE(shape_problem(Polygon{{{0, 0}, {1, 0}}}), "");
  EXPECT_NE(shape_problem(Polygon{{{0, 0}, {1, 0}, {1, 0}, {0, 1}}}), "");  // repeated vertex
  EXPECT_NE(shape_problem(Polygon{{{0, 0}, {1, 0}, {0, 1}, {0, 0}}}), "");  // first repeated at the end
  EXPECT_NE(shape_problem(Polygon{{{0, 0}, {0.1, 0.3}, {0.2, 0.6}}}), "");  // collinear: zero area
}

TEST(ShapeProblem, FindsSelfIntersection) {
  const std::string bow_tie = shape_problem(Polygon{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}});
  EXPECT_NE(bow_tie.find("cross"), std::string::npos) << bow_tie;
  // A vertex touching a non-adjacent edge: (1, 0) lies on the edge (0, 0)-(2, 0).
  EXPECT_NE(shape_problem(Polygon{{{0, 0}, {2, 0}, {2, 2}, {1, 0}}}), "");
  // A figure eight: two squares joined at the vertex (1, 1), visited twice.
  EXPECT_NE(shape_problem(Polygon{{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}}), "");
}

TEST(Lattice, CellAreas) {
  EXPECT_DOUBLE_EQ(lattice_cell_area(0.1, Lattice::square), 0.01);
  EXPECT_DOUBLE_EQ(lattice_cell_area(0.1, Lattice::hexagonal), 0.01 * std::sqrt(3.0) / 2);
}

TEST(Lattice, SquareRectangleIsFillRectangle) {
  for (const Rectangle r : {Rectangle{0, 0, 1, 0.5}, Rectangle{-0.3, 0.1, 0.1037, 0.4519}, Rectangle{0, 0, 0.146, 0.146}}) {
    for (const double dp : {0.01, 0.00365}) {
      const std::vector<Point> want = fill_rectangle(r, dp), got = fill_shape(r, dp, Lattice::square);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].x, want[i].x);
        EXPECT_EQ(got[i].y, want[i].y);
      }
    }
  }
}

// A polygon whose vertices lie on the cell corners of its lattice holds exactly area / dp^2.
TEST(Lattice, CellAlignedPolygonIsExact) {
  for (const bool clockwise : {false, true}) {
    const std::vector<Point> points = fill_shape(l_shape(clockwise), 0.1, Lattice::square);
    EXPECT_EQ(points.size(), 300u);
  }
}

// Over 200 circles, ellipses and irregular rotated pentagons of radius 5 dp to 79 dp at assorted
// offsets and angles, measured worst |n - area / cell area| in perimeters' worth of points:
// square lattice circle 0.139, ellipse 0.065, pentagon 0.095; hexagonal 0.086, 0.101, 0.104.
// The bound is 0.25 perimeter: a point count within a quarter row of the boundary.
TEST(Lattice, PointCountsMatchAreas) {
  const double dp = 0.01, tolerance = 0.25;
  for (const Lattice lattice : {Lattice::square, Lattice::hexagonal}) {
    const double cell = lattice_cell_area(dp, lattice);
    const auto error_in_perimeters = [&](const Shape& s, double perimeter_length) {
      const double n = static_cast<double>(fill_shape(s, dp, lattice).size());
      return std::abs(n - area(s) / cell) / (perimeter_length / dp);
    };
    double worst_circle = 0.0, worst_ellipse = 0.0, worst_polygon = 0.0;
    for (int k = 0; k < 200; ++k) {
      const double r = 0.05 + 0.0037 * k;
      const Point centre{0.013 * k, -0.0071 * k};
      worst_circle = std::max(worst_circle, error_in_perimeters(Circle{centre, r}, 2 * pi * r));
      const Ellipse e{centre, r, 0.4 * r + 0.01, 0.1 * k};
      worst_ellipse = std::max(worst_ellipse, error_in_perimeters(e, perimeter(e)));
      Polygon pentagon;
      const double radii[5] = {1.0, 0.7, 1.2, 0.5, 0.9};
      for (int v = 0; v < 5; ++v) {
        const double angle = 0.07 * k + 2 * pi * v / 5;
        pentagon.vertices.push_back({centre.x + r * radii[v] * std::cos(angle), centre.y + r * radii[v] * std::sin(angle)});
      }
      worst_polygon = std::max(worst_polygon, error_in_perimeters(pentagon, perimeter(pentagon)));
    }
    EXPECT_LT(worst_circle, tolerance);
    EXPECT_LT(worst_ellipse, tolerance);
    EXPECT_LT(worst_polygon, tolerance);
  }
}

TEST(Lattice, FilledPointsAreInside) {
  const Ellipse e{{0.3, -0.2}, 0.4, 0.15, 0.7};
  for (const Lattice lattice : {Lattice::square, Lattice::hexagonal})
    for (const Point& p : fill_shape(e, 0.01, lattice)) EXPECT_TRUE(contains(e, p));
}

// Every interior point of the hexagonal lattice has six nearest neighbours, all at dp.
TEST(Lattice, HexagonalNeighboursAtDp) {
  const double dp = 0.1;
  const std::vector<Point> points = fill_shape(Rectangle{0, 0, 2, 2}, dp, Lattice::hexagonal);
  const Point centre{1, 1};
  const Point middle = *std::min_element(points.begin(), points.end(), [&](Point a, Point b) {
    return std::hypot(a.x - centre.x, a.y - centre.y) < std::hypot(b.x - centre.x, b.y - centre.y);
  });
  int close = 0;
  for (const Point& p : points) {
    const double r = std::hypot(p.x - middle.x, p.y - middle.y);
    if (r > 0.0 && r < 1.5 * dp) {
      ++close;
      EXPECT_NEAR(r, dp, 1e-12);
    }
  }
  EXPECT_EQ(close, 6);
}

// The offsets of a wall point from the segment a -> b: along it, and to its left (negative on
// the right).
std::pair<double, double> along_and_left(Point a, Point b, Point p) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const double tx = (b.x - a.x) / length, ty = (b.y - a.y) / length;
  const double dx = p.x - a.x, dy = p.y - a.y;
  return {dx * tx + dy * ty, tx * dy - ty * dx};
}

TEST(SegmentWall, LayersBehindTheFaceOnTheRight) {
  const Point a{0.2, 0.1}, b{1.1, 0.7};
  const double dp = 0.02, length = std::hypot(0.9, 0.6);
  const int layers = 3;
  const long n = std::lround(length / dp);  // 54
  const double spacing = length / static_cast<double>(n);
  EXPECT_LE(std::abs(spacing - dp), dp / (2.0 * static_cast<double>(n)));
  const std::vector<Point> points = segment_wall(a, b, dp, layers);
  ASSERT_EQ(points.size(), static_cast<std::size_t>(layers * n));
  std::set<std::pair<long, long>> seen;  // (layer, index along)
  for (const Point& p : points) {
    const auto [along, left] = along_and_left(a, b, p);
    const long k = std::lround(-left / dp - 0.5), i = std::lround(along / spacing - 0.5);
    EXPECT_NEAR(-left, (static_cast<double>(k) + 0.5) * dp, 1e-12);
    EXPECT_NEAR(along, (static_cast<double>(i) + 0.5) * spacing, 1e-12);
    EXPECT_TRUE(k >= 0 && k < layers && i >= 0 && i < n);
    seen.insert({k, i});
  }
  EXPECT_EQ(seen.size(), points.size());
}

TEST(SegmentWall, ShortSegmentHasOnePointPerLayer) {
  const std::vector<Point> points = segment_wall({0, 0}, {0.004, 0}, 0.01, 2);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_NEAR(points[0].x, 0.002, 1e-15);
  EXPECT_NEAR(points[0].y, -0.005, 1e-15);
  EXPECT_NEAR(points[1].y, -0.015, 1e-15);
}

// A floor drawn left to right under a fluid rectangle: wall below, dp from the nearest fluid
// particle, the same gap tank_walls() leaves.
TEST(SegmentWall, FloorUnderFluidIsDpAway) {
  const double dp = 0.01;
  const Rectangle fluid{0, 0, 0.5, 0.2};
  const std::vector<Point> floor = segment_wall({0, 0}, {0.5, 0}, dp, 2);
  const std::vector<Point> water = fill_rectangle(fluid, dp);
  double closest = 1e300;
  for (const Point& w : floor) {
    EXPECT_LT(w.y, 0.0);
    for (const Point& f : water) closest = std::min(closest, std::hypot(w.x - f.x, w.y - f.y));
  }
  EXPECT_NEAR(closest, dp, 1e-12);
  double tank_closest = 1e300;
  for (const Point& w : tank_walls(fluid, dp, 2, false))
    for (const Point& f : water) tank_closest = std::min(tank_closest, std::hypot(w.x - f.x, w.y - f.y));
  EXPECT_NEAR(tank_closest, dp, 1e-12);
}

TEST(SegmentWall, RegionIsTheBand) {
  const Point a{0.2, 0.1}, b{1.1, 0.7};
  const double dp = 0.02;
  const Polygon band = segment_wall_region(a, b, dp, 3);
  EXPECT_EQ(shape_problem(band), "");
  EXPECT_NEAR(area(band), std::hypot(0.9, 0.6) * 3 * dp, 1e-12);
  for (const Point& p : segment_wall(a, b, dp, 3)) EXPECT_TRUE(contains(band, p));
  // Fluid dp/2 in front of the face (on the left) is not inside the wall.
  const double length = std::hypot(0.9, 0.6);
  const Point mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
  const Point front{mid.x - 0.5 * dp * (b.y - a.y) / length, mid.y + 0.5 * dp * (b.x - a.x) / length};
  EXPECT_FALSE(contains(band, front));
}

TEST(RectangleSolid, IsTheFilledPlate) {
  const Rectangle plate{0.1, 0.2, 0.4, 0.25};
  const std::vector<Point> solid = rectangle_solid(plate, 0.01), want = fill_rectangle(plate, 0.01);
  ASSERT_EQ(solid.size(), 150u);
  for (std::size_t i = 0; i < solid.size(); ++i) {
    EXPECT_EQ(solid[i].x, want[i].x);
    EXPECT_EQ(solid[i].y, want[i].y);
  }
}

TEST(ShapesOverlap, TouchingShapesDoNotOverlap) {
  for (const double dp : {0.1, 0.03}) {
    EXPECT_FALSE(shapes_overlap(Rectangle{0, 0, 1, 1}, Rectangle{1, 0, 2, 1}, dp));
    EXPECT_FALSE(shapes_overlap(Rectangle{0, 0, 1, 1}, Rectangle{0, 1, 1, 2}, dp));
    EXPECT_FALSE(shapes_overlap(Circle{{0, 0}, 1}, Rectangle{1, -1, 2, 1}, dp));  // tangent
    EXPECT_FALSE(shapes_overlap(l_shape(false), Rectangle{1, 1, 2, 2}, dp));      // fills the L's notch
  }
}

TEST(ShapesOverlap, IntersectingShapesOverlap) {
  EXPECT_TRUE(shapes_overlap(Circle{{0, 0}, 1}, Circle{{1.5, 0}, 1}, 0.05));
  EXPECT_FALSE(shapes_overlap(Circle{{0, 0}, 1}, Circle{{2.5, 0}, 1}, 0.05));
  EXPECT_TRUE(shapes_overlap(Rectangle{0, 0, 4, 4}, Circle{{2, 2}, 0.5}, 0.05));  // one inside the other
  EXPECT_TRUE(shapes_overlap(Circle{{2, 2}, 0.5}, Rectangle{0, 0, 4, 4}, 0.05));
  EXPECT_TRUE(shapes_overlap(l_shape(false), Ellipse{{1.5, 1.5}, 1, 0.2, pi / 4}, 0.05));
}

}  // namespace
}  // namespace sph
