#pragma once
// Quadtree (the paper's search structure): a node covering a square is split into four quadrants
// while it holds more than leaf_capacity particles, so the tree adapts to any distribution. Each
// node keeps the tight bounding box and the largest h of its particles; a query descends into a
// node only when the box lies within support * (h_i + h_max,node) / 2 of the particle, which keeps
// the search exact and tight for mixed smoothing lengths.

#include <cstdint>
#include <vector>

#include "sph/neighbours/csr_builder.hpp"
#include "sph/neighbours/neighbour_search.hpp"

namespace sph {

class QuadtreeSearch final : public NeighbourSearch {
 public:
  static constexpr std::uint32_t leaf_capacity = 16;
  static constexpr int max_depth = 32;  // coincident particles end up in one deep leaf

  std::string_view name() const override { return "quadtree"; }
  void build(const SearchInput& in, NeighbourList& out) override;

  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    double x_min, y_min, x_max, y_max;  // tight box of the node's particles
    double h_max;
    std::uint32_t begin, end;           // particles order_[begin, end)
    std::uint32_t first_child;          // 0 for a leaf (the root is never a child)
    std::uint32_t child_count;
  };

  void fill_node(const SearchInput& in, std::uint32_t index, std::uint32_t begin, std::uint32_t end,
                 double cx, double cy, double half, int depth);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
  CsrBuilder csr_;
};

}  // namespace sph
