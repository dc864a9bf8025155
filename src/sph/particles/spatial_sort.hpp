#pragma once
// Physical re-sort of the store into row-major cell order, so that particles close in space are
// close in memory and the neighbour candidates of a particle are a few contiguous runs.

#include "sph/particles/cell_grid.hpp"
#include "sph/particles/particle_store.hpp"

namespace sph {

// Reorders `store` by the cells of side `cell_size`; `grid` is reusable scratch.
void sort_by_cell(ParticleStore& store, double cell_size, CellGrid& grid);

}  // namespace sph
