#pragma once
// The one interface every neighbour backend implements. Physics code holds a NeighbourSearch&
// and never learns which backend it got.
//
// Particles i and j are neighbours when r_ij < support * h_ij, h_ij = (h_i + h_j) / 2, where
// `support` is the kernel's support in units of h. All backends decide with the same expression
// (within_support), so they return bitwise the same set.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "sph/neighbours/neighbour_list.hpp"

namespace sph {

struct SearchInput {
  std::span<const double> x, y, h;
  double support = 2.0;  // kernel support in units of h
  // Whose lists to build (nonzero: build it); empty: every particle's. The others' lists are empty,
  // and they are still found as neighbours of the listed ones.
  std::span<const std::uint8_t> listed = {};
  bool lists(std::size_t i) const { return listed.empty() || listed[i] != 0; }
};

inline double pair_cutoff(double h_i, double h_j, double support) {
  return support * 0.5 * (h_i + h_j);
}

inline bool within_support(double dx, double dy, double h_i, double h_j, double support) {
  const double cutoff = pair_cutoff(h_i, h_j, support);
  return dx * dx + dy * dy < cutoff * cutoff;
}

// Periodic lengths of the domain; 0 on an open axis.
struct Periodicity {
  double lx = 0.0, ly = 0.0;
};

// The separation across a periodic length: the nearest image. Odd in d (nearbyint rounds half
// to even), so a table of separations stays antisymmetric.
inline double minimum_image(double d, double length) { return d - length * std::nearbyint(d / length); }

class NeighbourSearch {
 public:
  virtual ~NeighbourSearch() = default;
  virtual std::string_view name() const = 0;
  // Fills `out` with the full list for the particles in `in`. Reuses out's capacity: once it has
  // grown to the working size, a build allocates nothing. Throws std::invalid_argument on a
  // non-finite position or a non-positive smoothing length, naming the particle.
  virtual void build(const SearchInput& in, NeighbourList& out) = 0;
  // The order the last build visited the particles in: position k held particle order()[k];
  // empty for a backend without a spatial order. Reordering the store by it
  // (ParticleStore::reorder) lays the particles out as this backend scans them, so the next
  // build's lists come out sorted without sorting and the pair loops walk memory forwards.
  virtual std::span<const std::uint32_t> search_order() const = 0;
};

enum class NeighbourBackend { brute_force, linked_cells, quadtree };

std::unique_ptr<NeighbourSearch> make_neighbour_search(NeighbourBackend backend);
// "brute_force", "linked_cells" or "quadtree"; throws std::invalid_argument otherwise.
NeighbourBackend parse_neighbour_backend(std::string_view name);
std::string_view to_string(NeighbourBackend backend);

// Checks the input as every backend must (finite x, y; h > 0), throwing with the particle index.
void validate_search_input(const SearchInput& in);

}  // namespace sph
