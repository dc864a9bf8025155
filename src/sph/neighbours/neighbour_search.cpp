#include "sph/neighbours/neighbour_search.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sph/neighbours/brute_force.hpp"
#include "sph/neighbours/linked_cells.hpp"
#include "sph/neighbours/quadtree.hpp"
#include "sph/particles/parallel.hpp"

namespace sph {

std::unique_ptr<NeighbourSearch> make_neighbour_search(NeighbourBackend backend) {
  switch (backend) {
    case NeighbourBackend::brute_force: return std::make_unique<BruteForceSearch>();
    case NeighbourBackend::linked_cells: return std::make_unique<LinkedCellSearch>();
    case NeighbourBackend::quadtree: return std::make_unique<QuadtreeSearch>();
  }
  throw std::invalid_argument("unknown neighbour backend");
}

NeighbourBackend parse_neighbour_backend(std::string_view name) {
  if (name == "brute_force") return NeighbourBackend::brute_force;
  if (name == "linked_cells") return NeighbourBackend::linked_cells;
  if (name == "quadtree") return NeighbourBackend::quadtree;
  throw std::invalid_argument("unknown neighbour backend '" + std::string(name) +
                              "' (choose linked_cells, quadtree or brute_force)");
}

std::string_view to_string(NeighbourBackend backend) {
  switch (backend) {
    case NeighbourBackend::brute_force: return "brute_force";
    case NeighbourBackend::linked_cells: return "linked_cells";
    case NeighbourBackend::quadtree: return "quadtree";
  }
  return "?";
}

void validate_search_input(const SearchInput& in) {
  const std::size_t n = in.x.size();
  if (in.y.size() != n || in.h.size() != n)
    throw std::invalid_argument("neighbour search: x, y and h differ in length");
  if (!(in.support > 0.0) || !std::isfinite(in.support))
    throw std::invalid_argument("neighbour search: support must be positive and finite");
  if (n > 0xFFFFFFFFu) throw std::invalid_argument("neighbour search: more than 2^32 particles");
  // One pass; only on failure do we look for the first offender, so the check costs one sweep.
  bool ok = true;
#pragma omp parallel for reduction(&& : ok) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i)
    ok = ok && std::isfinite(in.x[i]) && std::isfinite(in.y[i]) && in.h[i] > 0.0 && std::isfinite(in.h[i]);
  if (ok) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(in.x[i]) || !std::isfinite(in.y[i]))
      throw std::invalid_argument("neighbour search: particle " + std::to_string(i) +
                                  " has a non-finite position (" + std::to_string(in.x[i]) + ", " +
                                  std::to_string(in.y[i]) + ")");
    if (!(in.h[i] > 0.0) || !std::isfinite(in.h[i]))
      throw std::invalid_argument("neighbour search: particle " + std::to_string(i) +
                                  " has smoothing length h = " + std::to_string(in.h[i]) +
                                  " (must be positive and finite)");
  }
}

}  // namespace sph
