#pragma once
// Filling shapes with lattice points, and the particles of walls. Lattices are cell-centred: a
// rectangle [x0, x1] x [y0, y1] of spacing dp holds the points (x0 + (i + 1/2) dp, y0 + (j + 1/2) dp),
// so regions that touch share no points and a wall's first layer sits dp/2 outside the fluid it
// holds, dp from the nearest fluid particle. All functions take dp > 0 and a valid shape
// (shape_problem() empty).

#include <vector>

#include "sph/geometry/shapes.hpp"

namespace sph {

// square: rows dp apart, points dp apart along them.
// hexagonal: rows dp sqrt(3)/2 apart, every other row shifted by dp/2 along x, so each point's
// six nearest neighbours are all at distance dp.
enum class Lattice { square, hexagonal };

// The area each lattice point stands for: dp^2 (square), dp^2 sqrt(3)/2 (hexagonal). A particle's
// mass is rho0 times this.
double lattice_cell_area(double dp, Lattice lattice);

// The lattice points of spacing dp inside `r`: whole cells only, so a rectangle of width w holds
// floor(w / dp) columns (to round-off) and every point is at least dp/2 inside each edge.
std::vector<Point> fill_rectangle(const Rectangle& r, double dp);

// The lattice points strictly inside `shape` (contains()), on the lattice laid from the lower-left
// corner of its bounding box: the first row at y0 + row_spacing/2, its first point at x0 + dp/2.
// A rectangle on the square lattice gives exactly fill_rectangle()'s points.
std::vector<Point> fill_shape(const Shape& shape, double dp, Lattice lattice);

// The particles of a tank's walls: `layers` layers of spacing dp around the interior's bottom and
// sides (and top, when closed), corners filled.
std::vector<Point> tank_walls(const Rectangle& interior, double dp, int layers, bool closed_top);

// A straight wall whose face is the segment from a to b and whose solid lies to the RIGHT of a -> b:
// walk from a to b with the fluid on your left. (A floor drawn left to right has its wall below;
// a vessel's outline drawn anticlockwise has its walls outside.) The wall holds
// n = max(1, round(|b - a| / dp)) points along the segment, |b - a| / n apart and cell-centred
// (the first |b - a| / (2n) from a), in `layers` rows at distances (k + 1/2) dp behind the face,
// k = 0 .. layers - 1: layers * n points, the first row dp/2 behind the face like tank_walls().
// Two segment walls meeting at a corner do not fill it. Takes a != b and layers >= 1.
std::vector<Point> segment_wall(Point a, Point b, double dp, int layers);

// The band segment_wall() fills: the rectangle of length |b - a| and depth layers * dp behind the
// face, as a polygon (anticlockwise: a, behind a, behind b, b).
Polygon segment_wall_region(Point a, Point b, double dp, int layers);

// A plate: a solid rectangle of wall particles, the points of fill_rectangle(). Its solid region
// is `plate` itself.
std::vector<Point> rectangle_solid(const Rectangle& plate, double dp);

// Whether filling would put a point of one shape inside the other: some square-lattice point of
// `a` (fill_shape(a, dp, square)) lies strictly inside `b`, or one of `b`'s inside `a`. The check
// is discrete, so it answers for the particles rather than the shapes: shapes that only share an
// edge do not overlap, and an overlap thinner than about dp/2 may hold no lattice point and pass.
bool shapes_overlap(const Shape& a, const Shape& b, double dp);

}  // namespace sph
