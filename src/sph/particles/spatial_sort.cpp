#include "sph/particles/spatial_sort.hpp"

namespace sph {

void sort_by_cell(ParticleStore& store, double cell_size, CellGrid& grid) {
  grid.build(store.x, store.y, cell_size);
  store.reorder(grid.order());
}

}  // namespace sph
