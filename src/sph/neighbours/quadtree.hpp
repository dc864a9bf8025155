#pragma once
// Quadtree (the paper's search structure): a node covering a square is split into four quadrants
// while it holds more than leaf_capacity particles (up to 4 * leaf_capacity, only while its square
// is at least twice the smallest cutoff), so the tree adapts to any distribution. Each node keeps
// the tight bounding box and the largest h of its particles; the search descends into a node only
// when its box lies within support * (h_i + h_max,node) / 2, which keeps it exact and tight for
// mixed smoothing lengths.
//
// Built from Morton keys: the top levels come from one parallel counting sort by the key's
// leading bits, deeper levels (dense spots only) by partitioning on the next bits. Queries go
// leaf by leaf: the leaves near a leaf are found once, then filtered for each of its particles.

#include <cstdint>
#include <vector>

#include "sph/neighbours/csr_builder.hpp"
#include "sph/neighbours/gathered_particles.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/particles/cell_grid.hpp"

namespace sph {

class QuadtreeSearch final : public NeighbourSearch {
 public:
  static constexpr std::uint32_t leaf_capacity = 16;
  static constexpr int max_depth = 32;  // the keys' bits per axis; coincident particles share a deep leaf

  std::string_view name() const override { return "quadtree"; }
  void build(const SearchInput& in, NeighbourList& out) override;
  // Leaf by leaf in Morton order, by index inside a leaf.
  std::span<const std::uint32_t> search_order() const override { return order_; }

  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    double x_min = 0, y_min = 0, x_max = 0, y_max = 0;  // tight box of the node's particles
    double h_max = 0;
    std::uint32_t begin = 0, end = 0;  // particles order_[begin, end)
    std::uint32_t first_child = 0;     // children are contiguous
    std::uint32_t child_count = 0;     // 0 for a leaf
  };

  // One thread's list of the leaves near the leaf it visits; a cache line of its own, as the
  // list's size changes all the time.
  struct alignas(64) NearLeaves {
    std::vector<std::uint32_t> nodes;
  };

  void compute_keys(const SearchInput& in);
  void split(std::uint32_t index, int level, std::uint64_t prefix);
  void fit_boxes();
  void collect_near_leaves(const Node& leaf, double support, std::vector<std::uint32_t>& near) const;

  double root_side_ = 0;                  // side of the square the keys quantise
  double smallest_cutoff_ = 0;            // support * the smallest h
  int top_levels_ = 0;                    // tree levels resolved by the bucket sort
  std::vector<std::uint64_t> key_;        // Morton key by particle index
  std::vector<std::uint32_t> bucket_of_;  // the key's leading 2 * top_levels_ bits
  BucketSort buckets_;
  std::vector<std::uint32_t> order_;      // particle indices in tree order
  GatheredParticles particles_;           // in tree order
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> leaves_;     // in tree order
  std::vector<NearLeaves> near_leaves_;   // per thread
  CsrBuilder csr_;
};

}  // namespace sph
