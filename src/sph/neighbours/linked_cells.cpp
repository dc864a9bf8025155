#include "sph/neighbours/linked_cells.hpp"

#include <algorithm>

namespace sph {

void LinkedCellSearch::build(const SearchInput& in, NeighbourList& out) {
  validate_search_input(in);
  const std::size_t n = in.x.size();
  double h_max = 0.0;
#pragma omp parallel for reduction(max : h_max)
  for (std::size_t i = 0; i < n; ++i) h_max = std::max(h_max, in.h[i]);
  // Every pair cutoff support * (h_i + h_j) / 2 is at most support * h_max.
  grid_.build(in.x, in.y, n == 0 ? 1.0 : in.support * h_max);

  const auto order = grid_.order();
  const auto cell_start = grid_.cell_start();
  const auto cell_of = grid_.cell_of();
  sorted_x_.resize(n);
  sorted_y_.resize(n);
  sorted_h_.resize(n);
#pragma omp parallel for
  for (std::size_t k = 0; k < n; ++k) {
    sorted_x_[k] = in.x[order[k]];
    sorted_y_[k] = in.y[order[k]];
    sorted_h_[k] = in.h[order[k]];
  }

  const std::size_t nx = grid_.nx(), ny = grid_.ny();
  const double support = in.support;
  csr_.build(
      order,
      [&](std::uint32_t i, std::vector<std::uint32_t>& found) {
        const double xi = in.x[i], yi = in.y[i], hi = in.h[i];
        const std::size_t cx = cell_of[i] % nx, cy = cell_of[i] / nx;
        const std::size_t x_lo = cx > 0 ? cx - 1 : 0, x_hi = std::min(cx + 1, nx - 1);
        const std::size_t y_lo = cy > 0 ? cy - 1 : 0, y_hi = std::min(cy + 1, ny - 1);
        for (std::size_t row = y_lo; row <= y_hi; ++row) {
          const std::size_t begin = cell_start[row * nx + x_lo], end = cell_start[row * nx + x_hi + 1];
          for (std::size_t k = begin; k < end; ++k) {
            if (within_support(xi - sorted_x_[k], yi - sorted_y_[k], hi, sorted_h_[k], support) &&
                order[k] != i)
              found.push_back(order[k]);
          }
        }
      },
      out);
}

}  // namespace sph
