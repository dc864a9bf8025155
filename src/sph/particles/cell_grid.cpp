#include "sph/particles/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

void CellGrid::build(std::span<const double> x, std::span<const double> y, double min_cell_size) {
  const std::size_t n = x.size();
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
#pragma omp parallel for reduction(min : x_min, y_min) reduction(max : x_max, y_max)
  for (std::size_t i = 0; i < n; ++i) {
    x_min = std::min(x_min, x[i]);
    x_max = std::max(x_max, x[i]);
    y_min = std::min(y_min, y[i]);
    y_max = std::max(y_max, y[i]);
  }
  if (n == 0) x_min = x_max = y_min = y_max = 0.0;

  // Cells per axis as doubles first: a huge box must not overflow the integer conversion.
  const double cap = static_cast<double>(max_cells(n));
  double cell = min_cell_size;
  double cells_x = std::floor((x_max - x_min) / cell) + 1.0;
  double cells_y = std::floor((y_max - y_min) / cell) + 1.0;
  while (cells_x * cells_y > cap) {
    cell *= std::max(1.01, std::sqrt(cells_x * cells_y / cap));
    cells_x = std::floor((x_max - x_min) / cell) + 1.0;
    cells_y = std::floor((y_max - y_min) / cell) + 1.0;
  }
  cell_size_ = cell;
  x0_ = x_min;
  y0_ = y_min;
  nx_ = static_cast<std::size_t>(cells_x);
  ny_ = static_cast<std::size_t>(cells_y);

  const double inv_cell = 1.0 / cell;
  const std::size_t cells = nx_ * ny_;
  cell_of_.resize(n);
#pragma omp parallel for
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min(static_cast<std::size_t>((x[i] - x0_) * inv_cell), nx_ - 1);
    const auto cy = std::min(static_cast<std::size_t>((y[i] - y0_) * inv_cell), ny_ - 1);
    cell_of_[i] = static_cast<std::uint32_t>(cy * nx_ + cx);
  }

  // Counting sort: stable, so particles inside a cell stay in index order.
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[cell_start_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  // The scatter advanced each start to the next cell's start; shift back by one cell.
  for (std::size_t c = cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}

}  // namespace sph
