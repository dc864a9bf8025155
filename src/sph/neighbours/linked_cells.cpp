#include "sph/neighbours/linked_cells.hpp"
#include "sph/particles/parallel.hpp"

#include <algorithm>

namespace sph {

void LinkedCellSearch::build(const SearchInput& in, NeighbourList& out) {
  validate_search_input(in);
  const std::size_t n = in.x.size();
  double h_max = 0.0;
#pragma omp parallel for reduction(max : h_max) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) h_max = std::max(h_max, in.h[i]);
  // Every pair cutoff support * (h_i + h_j) / 2 is at most support * h_max.
  grid_.build(in.x, in.y, n == 0 ? 1.0 : in.support * h_max);
  particles_.gather(in, grid_.order());

  const auto cell_start = grid_.cell_start();
  const std::size_t nx = grid_.nx(), ny = grid_.ny();
  // One work item per cell: its particles share the three runs of candidates.
  csr_.build(
      n, grid_.cell_count(),
      [&](std::size_t cell, CsrBuilder::Writer& writer) {
        if (cell_start[cell] == cell_start[cell + 1]) return;
        const std::size_t cx = cell % nx, cy = cell / nx;
        const std::size_t x_lo = cx > 0 ? cx - 1 : 0, x_hi = std::min(cx + 1, nx - 1);
        const std::size_t y_lo = cy > 0 ? cy - 1 : 0, y_hi = std::min(cy + 1, ny - 1);
        std::size_t run_begin[3], run_end[3], runs = 0, candidates = 0;
        for (std::size_t row = y_lo; row <= y_hi; ++row, ++runs) {
          run_begin[runs] = cell_start[row * nx + x_lo];
          run_end[runs] = cell_start[row * nx + x_hi + 1];
          candidates += run_end[runs] - run_begin[runs];
        }
        for (std::size_t k = cell_start[cell]; k < cell_start[cell + 1]; ++k) {
          std::uint32_t* found = writer.room(candidates);
          std::size_t count = 0;
          for (std::size_t r = 0; r < runs; ++r)
            count += find_neighbours_in_run(particles_, k, run_begin[r], run_end[r], in.support, found + count);
          writer.keep(count);
          writer.close(particles_.index[k]);
        }
      },
      out);
}

}  // namespace sph
