#pragma once
// Linked cells: a uniform grid of side support * h_max (counting sort, see CellGrid); the
// neighbours of a particle lie in its own and the 8 surrounding cells. In row-major cell order the
// three cells of one grid row are one contiguous run of the sorted arrays, so each particle scans
// three runs of memory.

#include "sph/particles/cell_grid.hpp"
#include "sph/neighbours/csr_builder.hpp"
#include "sph/neighbours/gathered_particles.hpp"
#include "sph/neighbours/neighbour_search.hpp"

namespace sph {

class LinkedCellSearch final : public NeighbourSearch {
 public:
  std::string_view name() const override { return "linked_cells"; }
  void build(const SearchInput& in, NeighbourList& out) override;
  // Row-major cell order: the order sort_by_cell gives with the cell size support * h_max.
  std::span<const std::uint32_t> search_order() const override { return grid_.order(); }

  const CellGrid& grid() const { return grid_; }

 private:
  CellGrid grid_;
  GatheredParticles particles_;  // in cell order
  CsrBuilder csr_;
};

}  // namespace sph
