#include "sph/diagnostics/enclosed_voids.hpp"

#include "sph/diagnostics/cover_grid.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

namespace sph {

namespace {

// near_wall: free, within a wall particle's reach (the outside's flood starts there).
enum Cell : std::uint8_t { free_cell, claimed, near_wall, outside, enclosed };

}  // namespace

VoidMap find_enclosed_voids(const ParticleStore& s, double rho0, double gap, Periodicity periodicity, double x_origin,
                            double y_origin) {
  VoidMap map;
  const std::size_t n = s.size();
  map.borders_outside.assign(n, 0);
  map.borders_void.assign(n, 0);
  map.depth.assign(n, 0.0);
  double s_min = std::numeric_limits<double>::infinity(), s_max = 0.0;
  double xa = s_min, xb = -s_min, ya = s_min, yb = -s_min;
  for (std::size_t i = 0; i < n; ++i) {
    const double spacing = particle_spacing(s.m[i], rho0);
    s_max = std::max(s_max, spacing);
    if (s.kind[i] != ParticleKind::fluid) continue;
    s_min = std::min(s_min, spacing);
    xa = std::min(xa, s.x[i]), xb = std::max(xb, s.x[i]), ya = std::min(ya, s.y[i]), yb = std::max(yb, s.y[i]);
  }
  if (!std::isfinite(s_min)) return map;

  // Cells of half the finest spacing over the fluid and a margin round it, coarser if the grid
  // would pass 1.6e7 cells (a tiny daughter in a huge domain, a splash far above the tank: voids
  // smaller than a cell then go unseen); a periodic axis spans its length [origin, origin +
  // length) exactly. Walls beyond the margin cannot enclose what the margin's free cells do not
  // already reach (5 B a cell: the tank's empty upper part would cost ~200 B a particle).
  const double margin = gap * s_max + 2.0 * s_min;
  const bool wrap_x = periodicity.lx > 0.0, wrap_y = periodicity.ly > 0.0;
  const double x0 = wrap_x ? x_origin : xa - margin, y0 = wrap_y ? y_origin : ya - margin;
  const double width = wrap_x ? periodicity.lx : xb - xa + 2.0 * margin;
  const double height = wrap_y ? periodicity.ly : yb - ya + 2.0 * margin;
  const double c = std::max(0.5 * s_min, std::sqrt(width * height / 1.6e7));
  const long nx = std::max(1L, std::lround(std::ceil(width / c))), ny = std::max(1L, std::lround(std::ceil(height / c)));
  const CoverGrid g{x0, y0, wrap_x ? width / static_cast<double>(nx) : c, wrap_y ? height / static_cast<double>(ny) : c,
               nx, ny, wrap_x, wrap_y};

  std::vector<std::uint8_t> cell(static_cast<std::size_t>(g.nx * g.ny), free_cell);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 0.5 * gap * particle_spacing(s.m[i], rho0);
    if (s.kind[i] == ParticleKind::fluid)
      g.for_cells_within(s.x[i], s.y[i], r, [&](std::size_t k) { cell[k] = claimed; });
    else
      g.for_cells_within(s.x[i], s.y[i], r, [&](std::size_t k) {
        if (cell[k] == free_cell) cell[k] = near_wall;
      });
  }

  // Marks every free cell 4-connected to the queued ones; returns how many it marked.
  std::deque<std::size_t> queue;
  auto flood = [&](Cell mark, std::vector<std::size_t>* members) {
    std::size_t count = 0;
    while (!queue.empty()) {
      const std::size_t k = queue.front();
      queue.pop_front();
      ++count;
      if (members) members->push_back(k);
      const long i = static_cast<long>(k % static_cast<std::size_t>(g.nx)), j = static_cast<long>(k / static_cast<std::size_t>(g.nx));
      for (const auto& [di, dj] : {std::pair{1L, 0L}, {-1L, 0L}, {0L, 1L}, {0L, -1L}}) {
        long a = i + di, b = j + dj;
        if (!g.resolve(a, b)) continue;
        const std::size_t m = g.index(a, b);
        if (cell[m] == free_cell) {
          cell[m] = mark;
          queue.push_back(m);
        }
      }
    }
    return count;
  };

  // The outside: free cells reached from the border (non-periodic axes) or from a wall.
  for (std::size_t k = 0; k < cell.size(); ++k) {
    const long i = static_cast<long>(k % static_cast<std::size_t>(g.nx)), j = static_cast<long>(k / static_cast<std::size_t>(g.nx));
    const bool border = (!g.wrap_x && (i == 0 || i == g.nx - 1)) || (!g.wrap_y && (j == 0 || j == g.ny - 1));
    if ((border && cell[k] == free_cell) || cell[k] == near_wall) {
      cell[k] = outside;
      queue.push_back(k);
    }
  }
  flood(outside, nullptr);

  // What is left free is enclosed: label each void, keep its area in cells. The labels are kept
  // by enclosed cell, sorted by cell (enclosed cells are few; a label a cell was 4 B).
  std::vector<std::pair<std::size_t, std::uint32_t>> region_of;
  std::vector<std::size_t> region_cells{0}, members;
  for (std::size_t k = 0; k < cell.size(); ++k) {
    if (cell[k] != free_cell) continue;
    cell[k] = enclosed;
    queue.push_back(k);
    members.clear();
    region_cells.push_back(flood(enclosed, &members));
    for (const std::size_t q : members) region_of.emplace_back(q, static_cast<std::uint32_t>(region_cells.size() - 1));
  }
  std::sort(region_of.begin(), region_of.end());
  const auto region = [&](std::size_t k) {
    return std::lower_bound(region_of.begin(), region_of.end(), std::pair<std::size_t, std::uint32_t>{k, 0})->second;
  };
  map.void_regions = region_cells.size() - 1;

  // Depth below the outside: a chamfer distance (straight and diagonal steps, within 8 % of the
  // Euclidean; two sweeps, repeated so that a wrapped axis carries distances across its seam).
  std::vector<float> depth(cell.size(), std::numeric_limits<float>::infinity());  // float: 4 bytes a cell
  for (std::size_t k = 0; k < cell.size(); ++k)
    if (cell[k] == outside) depth[k] = 0.0f;
  const float straight_x = static_cast<float>(g.cx), straight_y = static_cast<float>(g.cy);
  const float diagonal = static_cast<float>(std::hypot(g.cx, g.cy));
  auto relax = [&](long i, long j, long di, long dj, float w) {
    long a = i + di, b = j + dj;
    if (!g.resolve(a, b)) return;
    float& d = depth[g.index(i, j)];
    d = std::min(d, depth[g.index(a, b)] + w);
  };
  for (int repeat = 0; repeat < (g.wrap_x || g.wrap_y ? 2 : 1); ++repeat) {
    for (long j = 0; j < g.ny; ++j)
      for (long i = 0; i < g.nx; ++i) {
        relax(i, j, -1, 0, straight_x), relax(i, j, 0, -1, straight_y);
        relax(i, j, -1, -1, diagonal), relax(i, j, 1, -1, diagonal);
      }
    for (long j = g.ny - 1; j >= 0; --j)
      for (long i = g.nx - 1; i >= 0; --i) {
        relax(i, j, 1, 0, straight_x), relax(i, j, 0, 1, straight_y);
        relax(i, j, 1, 1, diagonal), relax(i, j, -1, 1, diagonal);
      }
  }

  std::size_t largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] != ParticleKind::fluid) continue;
    const double r = 0.5 * gap * particle_spacing(s.m[i], rho0) + std::max(g.cx, g.cy);
    std::size_t best = 0;
    g.for_cells_within(s.x[i], s.y[i], r, [&](std::size_t k) {
      if (cell[k] == outside) map.borders_outside[i] = 1;
      if (cell[k] == enclosed) {
        map.borders_void[i] = 1;
        const std::uint32_t label = region(k);
        if (region_cells[label] > region_cells[best]) best = label;
      }
    });
    if (best != 0 && region_cells[best] > largest) {
      largest = region_cells[best];
      map.largest_void_particle = i;
    }
    long a = static_cast<long>(std::floor((s.x[i] - g.x0) / g.cx)), b = static_cast<long>(std::floor((s.y[i] - g.y0) / g.cy));
    map.depth[i] = g.resolve(a, b) ? static_cast<double>(depth[g.index(a, b)]) : 0.0;
  }
  return map;
}

}  // namespace sph
