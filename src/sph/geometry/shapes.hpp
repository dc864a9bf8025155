#pragma once
// Plane shapes that scenes are drawn with and diagnostics measure against.
//
// Shapes are open sets: a point exactly on the boundary is outside (decided to round-off on
// curves and slanted edges, exactly on axis-aligned edges). So two regions that share an edge have
// no point in common, and a lattice point that lands on a region's edge belongs to neither side.

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace sph {

struct Point {
  double x, y;
};

struct Rectangle {
  double x0, y0, x1, y1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

struct Circle {
  Point centre;
  double radius;
};

// Semi-axis `a` lies along the direction at `angle` radians anticlockwise from the x axis, `b`
// across it.
struct Ellipse {
  Point centre;
  double a, b;
  double angle = 0.0;
};

// A simple polygon (its edges do not cross), vertices in either orientation, the closing edge
// from the last vertex back to the first implied.
struct Polygon {
  std::vector<Point> vertices;
};

using Shape = std::variant<Rectangle, Circle, Ellipse, Polygon>;

// Whether `p` is strictly inside. One overload per shape so that lattice loops over a polygon
// do not copy it into a Shape for every point.
bool contains(const Rectangle& r, Point p);
bool contains(const Circle& c, Point p);
bool contains(const Ellipse& e, Point p);
bool contains(const Polygon& polygon, Point p);  // even-odd rule
bool contains(const Shape& shape, Point p);

// The smallest axis-aligned rectangle holding the shape.
Rectangle bounding_box(const Shape& shape);

// The enclosed area; a polygon's by the shoelace formula, whatever its orientation.
double area(const Shape& shape);

// "rectangle", "circle", "ellipse" or "polygon", for messages.
std::string_view shape_name(const Shape& shape);

// What makes a shape unusable as a region, in words for a message ("polygon edges 0-1 and 2-3
// cross at ..."), or an empty string when it is valid: a rectangle or circle or ellipse without
// positive extent; a polygon with fewer than 3 vertices, a repeated consecutive vertex (the first
// repeated at the end included), zero area, or edges that cross or touch away from their shared
// vertex.
std::string shape_problem(const Shape& shape);

}  // namespace sph
