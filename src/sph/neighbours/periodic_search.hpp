#pragma once
// Periodic axes for any backend: the particles within one cutoff of a periodic boundary get
// image copies on the other side, the wrapped backend searches the particles and their images,
// and every image found is mapped back to its particle. All backends see the same images and
// decide with the same expression, so they still return bitwise the same set.

#include <memory>
#include <vector>

#include "sph/neighbours/neighbour_search.hpp"

namespace sph {

// A periodic box: [x0, x0 + lx) and/or [y0, y0 + ly); a length of 0 leaves that axis open.
// Particles must lie inside it (the solver wraps them), and each periodic length must exceed
// twice the largest cutoff, so that no pair meets through two images.
struct PeriodicBox {
  double x0 = 0.0, lx = 0.0, y0 = 0.0, ly = 0.0;
};

class PeriodicSearch final : public NeighbourSearch {
 public:
  PeriodicSearch(std::unique_ptr<NeighbourSearch> inner, PeriodicBox box);
  std::string_view name() const override { return inner_->name(); }
  void build(const SearchInput& in, NeighbourList& out) override;
  std::span<const std::uint32_t> search_order() const override { return order_; }

 private:
  std::unique_ptr<NeighbourSearch> inner_;
  PeriodicBox box_;
  std::vector<double> x_, y_, h_;       // the particles, then their images
  std::vector<std::uint32_t> source_;   // the particle each image copies
  std::vector<std::uint8_t> listed_;    // whose lists to build: the listed particles, not their images
  std::vector<std::uint32_t> order_;    // the inner search order without the images
  NeighbourList extended_;
};

}  // namespace sph
