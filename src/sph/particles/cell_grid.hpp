#pragma once
// A uniform grid over the particles' bounding box, filled by a counting sort: the particles of
// cell c are order[cell_start[c] .. cell_start[c+1]), cells in row-major order (c = cy * nx + cx),
// particles inside a cell by increasing index. The grid never has more than max_cells cells: when
// the bounding box is huge for the particle count, the cells are made larger instead (still exact
// for any search radius <= cell size, only slower), so memory stays O(N).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sph {

// Stable counting sort of items 0..n-1 by bucket, parallel over the OpenMP threads: each thread
// counts and scatters a contiguous block of items, so the result does not depend on the thread
// count. Buffers persist, so a sort at steady state allocates nothing.
class BucketSort {
 public:
  // bucket_of[i] < buckets for every item i.
  void sort(std::span<const std::uint32_t> bucket_of, std::size_t buckets);

  // Items by bucket, then by index.
  std::span<const std::uint32_t> order() const { return order_; }
  // The items of bucket b are order[bucket_start[b] .. bucket_start[b+1]).
  std::span<const std::uint32_t> bucket_start() const { return bucket_start_; }

 private:
  std::vector<std::uint32_t> order_, bucket_start_;
  std::vector<std::uint32_t> thread_offsets_;  // per thread and bucket: count, then scatter position
};

class CellGrid {
 public:
  // Bins the points into cells of side at least `min_cell_size` (> 0), enough more that two points
  // whose computed distance along each axis is below min_cell_size are in the same or adjacent cells.
  void build(std::span<const double> x, std::span<const double> y, double min_cell_size);

  // The cap on the cell count for n particles.
  static std::size_t max_cells(std::size_t n) { return 4 * n + 64; }

  double cell_size() const { return cell_size_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  std::size_t nx() const { return nx_; }
  std::size_t ny() const { return ny_; }
  std::size_t cell_count() const { return nx_ * ny_; }

  std::span<const std::uint32_t> order() const { return sort_.order(); }
  std::span<const std::uint32_t> cell_start() const { return sort_.bucket_start(); }
  std::span<const std::uint32_t> cell_of() const { return cell_of_; }  // by particle index

 private:
  double cell_size_ = 0, x0_ = 0, y0_ = 0;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_of_;
  BucketSort sort_;
};

}  // namespace sph
