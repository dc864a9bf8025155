#pragma once
// Filling shapes with lattice points. Lattices are cell-centred: a rectangle [x0, x1] x [y0, y1]
// of spacing dp holds the points (x0 + (i + 1/2) dp, y0 + (j + 1/2) dp), so regions that touch
// share no points and a wall's first layer sits dp/2 outside the fluid it holds, dp from the
// nearest fluid particle.

#include <vector>

#include "sph/geometry/shapes.hpp"

namespace sph {

// The lattice points of spacing dp inside `r`.
std::vector<Point> fill_rectangle(const Rectangle& r, double dp);

// The particles of a tank's walls: `layers` layers of spacing dp around the interior's bottom and
// sides (and top, when closed), corners filled.
std::vector<Point> tank_walls(const Rectangle& interior, double dp, int layers, bool closed_top);

}  // namespace sph
