#include "sph/neighbours/linked_cells.hpp"
#include "sph/particles/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

void LinkedCellSearch::build(const SearchInput& in, NeighbourList& out) {
  validate_search_input(in);
  const std::size_t n = in.x.size();
  double h_min = std::numeric_limits<double>::infinity(), h_max = 0.0;
#pragma omp parallel for reduction(min : h_min) reduction(max : h_max) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) {
    h_min = std::min(h_min, in.h[i]);
    h_max = std::max(h_max, in.h[i]);
  }
  grid_.build(in.x, in.y, n == 0 ? 1.0 : in.support * h_min);
  particles_.gather(in, grid_.order());

  const auto cell_start = grid_.cell_start();
  const std::size_t nx = grid_.nx(), ny = grid_.ny(), cells = grid_.cell_count();
  const double cell = grid_.cell_size(), support = in.support;
  // With one h every neighbour is in the 3 x 3 block (the cells are no smaller than the cutoff),
  // and the cells' h bounds below are not needed: 24 B a cell, as much as 39 B a particle of a
  // dam break, whose grid spans the whole tank.
  const bool one_h = h_min == h_max;
  if (!one_h) {
    cell_h_max_.resize(cells);
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
    for (std::size_t c = 0; c < cells; ++c) {
      double h = 0.0;
      for (std::uint32_t k = cell_start[c]; k < cell_start[c + 1]; ++k) h = std::max(h, particles_.h[k]);
      cell_h_max_[c] = h;
    }
    // No pair reaches further than support * h_max: `widest` cells. near_h_max_[c] is the largest
    // h within that many cells of c (a max filter, by rows then by columns), which bounds the h of
    // every possible neighbour of c's particles.
    const auto widest = static_cast<std::size_t>(std::ceil(support * h_max / cell));
    row_h_max_.resize(cells);
    near_h_max_.resize(cells);
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
    for (std::size_t c = 0; c < cells; ++c) {
      const std::size_t cx = c % nx, row = c - cx;
      double h = 0.0;
      for (std::size_t col = cx > widest ? cx - widest : 0; col <= std::min(cx + widest, nx - 1); ++col)
        h = std::max(h, cell_h_max_[row + col]);
      row_h_max_[c] = h;
    }
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
    for (std::size_t c = 0; c < cells; ++c) {
      const std::size_t cx = c % nx, cy = c / nx;
      double h = 0.0;
      for (std::size_t row = cy > widest ? cy - widest : 0; row <= std::min(cy + widest, ny - 1); ++row)
        h = std::max(h, row_h_max_[row * nx + cx]);
      near_h_max_[c] = h;
    }
  }
  // Binning rounds by a few ulps of the cell coordinate; the grid's cells are larger than asked by
  // 8 epsilon (q_max + 1) for that, and the gap between two cells is taken that much smaller, so
  // that no pair within its cutoff is ever skipped.
  const double slack = 8.0 * std::numeric_limits<double>::epsilon() * (double(std::max(nx, ny)) + 1.0) * cell;
  const auto gap = [&](std::size_t a, std::size_t b) {  // between cells a and b along one axis
    const std::size_t cells_between = a > b + 1 ? a - b - 1 : b > a + 1 ? b - a - 1 : 0;
    return std::max(double(cells_between) * cell - slack, 0.0);
  };
  runs_.resize(std::max(runs_.size(), static_cast<std::size_t>(omp_get_max_threads())));
  for (Runs& r : runs_) {  // buffers of their own pages' worth, so that two threads never share a line
    r.begin.reserve(1024);
    r.end.reserve(1024);
  }
  // One work item per cell: its particles share the runs of candidates.
  csr_.build(
      n, cells,
      [&](std::size_t item, CsrBuilder::Writer& writer) {
        if (cell_start[item] == cell_start[item + 1]) return;
        if (!in.listed.empty()) {  // a cell none of whose particles is listed gets empty lists, and no runs
          bool any = false;
          for (std::size_t k = cell_start[item]; k < cell_start[item + 1] && !any; ++k) any = in.lists(particles_.index[k]);
          if (!any) {
            for (std::size_t k = cell_start[item]; k < cell_start[item + 1]; ++k) writer.close(particles_.index[k]);
            return;
          }
        }
        const std::size_t cx = item % nx, cy = item / nx;
        const double h_cell = one_h ? h_max : cell_h_max_[item];
        // How many cells away a neighbour can be (at least 1: the cells are no smaller than the
        // smallest cutoff); a cell among cells like it needs its 3 x 3 block.
        const std::size_t reach =
            one_h ? 1
                  : std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(
                                                 pair_cutoff(h_cell, near_h_max_[item], support) / cell)));
        const std::size_t x_lo = cx > reach ? cx - reach : 0, x_hi = std::min(cx + reach, nx - 1);
        const std::size_t y_lo = cy > reach ? cy - reach : 0, y_hi = std::min(cy + reach, ny - 1);
        Runs& runs = runs_[static_cast<std::size_t>(omp_get_thread_num())];
        runs.begin.clear();
        runs.end.clear();
        std::size_t candidates = 0;
        for (std::size_t row = y_lo; row <= y_hi; ++row) {
          if (reach == 1) {  // the whole row of the 3 x 3 block: one run
            runs.begin.push_back(cell_start[row * nx + x_lo]);
            runs.end.push_back(cell_start[row * nx + x_hi + 1]);
            candidates += runs.end.back() - runs.begin.back();
            continue;
          }
          const double gy = gap(row, cy);
          bool open = false;
          for (std::size_t col = x_lo; col <= x_hi + 1; ++col) {
            const std::size_t other = row * nx + col;
            // Cells within the pair cutoff of this one (an empty cell adds nothing, keeps a run going).
            bool near = false;
            if (col <= x_hi) {
              const double gx = gap(col, cx), cutoff = pair_cutoff(h_cell, cell_h_max_[other], support);
              near = cell_start[other] == cell_start[other + 1] || gx * gx + gy * gy < cutoff * cutoff;
            }
            if (near && !open) runs.begin.push_back(cell_start[other]);
            if (!near && open) {
              runs.end.push_back(cell_start[other]);
              candidates += runs.end.back() - runs.begin.back();
            }
            open = near;
          }
        }
        for (std::size_t k = cell_start[item]; k < cell_start[item + 1]; ++k) {
          if (!in.lists(particles_.index[k])) {
            writer.close(particles_.index[k]);
            continue;
          }
          std::uint32_t* found = writer.room(candidates);
          std::size_t count = 0;
          for (std::size_t r = 0; r < runs.begin.size(); ++r)
            count += find_neighbours_in_run(particles_, k, runs.begin[r], runs.end[r], support, found + count);
          writer.keep(count);
          writer.close(particles_.index[k]);
        }
      },
      out);
  out.listed.assign(in.listed.begin(), in.listed.end());
}

}  // namespace sph
