#include "sph/neighbours/quadtree.hpp"
#include "sph/particles/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {
namespace {

// Spreads the 32 bits of v to the even bits of the result.
std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | x << 16) & 0x0000FFFF0000FFFFull;
  x = (x | x << 8) & 0x00FF00FF00FF00FFull;
  x = (x | x << 4) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | x << 2) & 0x3333333333333333ull;
  x = (x | x << 1) & 0x5555555555555555ull;
  return x;
}

// Distance along one axis from [lo, hi] (a box's side, or a point) to [box_lo, box_hi]; 0 if they overlap.
double gap(double box_lo, double box_hi, double lo, double hi) {
  return std::max(std::max(box_lo - hi, lo - box_hi), 0.0);
}

}  // namespace

void QuadtreeSearch::compute_keys(const SearchInput& in) {
  const std::size_t n = in.x.size();
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_min = x_min, y_max = -x_min;
  double h_min = x_min;
#pragma omp parallel for reduction(min : x_min, y_min, h_min) reduction(max : x_max, y_max) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) {
    h_min = std::min(h_min, in.h[i]);
    x_min = std::min(x_min, in.x[i]);
    x_max = std::max(x_max, in.x[i]);
    y_min = std::min(y_min, in.y[i]);
    y_max = std::max(y_max, in.y[i]);
  }
  // Quantise to 2^32 steps per axis over the bounding square. The keys only group particles;
  // the search is exact whatever they are, so rounding and overflow just clamp.
  const double side = std::max(x_max - x_min, y_max - y_min);
  root_side_ = side;
  smallest_cutoff_ = in.support * h_min;
  const double scale = side > 0.0 ? 4294967296.0 / side : 0.0;
  const auto quantise = [scale](double offset) {
    const double q = offset * scale;
    return q < 4294967295.0 ? static_cast<std::uint32_t>(q) : 0xFFFFFFFFu;
  };
  // As many bucket levels as keep the buckets no more than the particles: a few per bucket at
  // uniform density, and O(N) memory for any box.
  top_levels_ = 0;
  while (top_levels_ < 15 && (std::size_t{4} << (2 * top_levels_)) <= n) ++top_levels_;
  const int bucket_shift = 64 - 2 * top_levels_;
  key_.resize(n);
  bucket_of_.resize(n);
#pragma omp parallel for if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) {
    key_[i] = spread_bits(quantise(in.x[i] - x_min)) | spread_bits(quantise(in.y[i] - y_min)) << 1;
    bucket_of_[i] = top_levels_ == 0 ? 0u : static_cast<std::uint32_t>(key_[i] >> bucket_shift);
  }
}

void QuadtreeSearch::split(std::uint32_t index, int level, std::uint64_t prefix) {
  const std::uint32_t begin = nodes_[index].begin, end = nodes_[index].end;
  // Quadrants much smaller than the cutoff would only add box tests to every query: a node under
  // twice the smallest cutoff stays a leaf while it is small.
  const bool leaf = end - begin <= leaf_capacity || level == max_depth ||
                    (end - begin <= 4 * leaf_capacity && std::ldexp(root_side_, -level) < 2.0 * smallest_cutoff_);
  if (leaf) {
    leaves_.push_back(index);
    return;
  }
  // Child c (0..3: SW, SE, NW, NE) holds order_[bounds[c], bounds[c+1]).
  std::uint32_t bounds[5];
  if (level < top_levels_) {
    // Each child is a run of whole buckets.
    const std::uint64_t buckets_per_child = std::uint64_t{1} << (2 * (top_levels_ - level - 1));
    const auto bucket_start = buckets_.bucket_start();
    for (std::uint64_t c = 0; c <= 4; ++c) bounds[c] = bucket_start[(4 * prefix + c) * buckets_per_child];
  } else {
    // Inside one bucket: partition on the key's next two bits, y first, then x.
    const int shift = 62 - 2 * level;
    const auto below = [&](int bit) {
      return [this, shift, bit](std::uint32_t j) { return ((key_[j] >> (shift + bit)) & 1u) == 0; };
    };
    std::uint32_t* const first = order_.data() + begin;
    std::uint32_t* const last = order_.data() + end;
    std::uint32_t* const north = std::partition(first, last, below(1));
    bounds[0] = begin;
    bounds[1] = static_cast<std::uint32_t>(std::partition(first, north, below(0)) - order_.data());
    bounds[2] = static_cast<std::uint32_t>(north - order_.data());
    bounds[3] = static_cast<std::uint32_t>(std::partition(north, last, below(0)) - order_.data());
    bounds[4] = end;
  }
  // Only non-empty quadrants become children, stored contiguously.
  const auto first_child = static_cast<std::uint32_t>(nodes_.size());
  std::uint32_t quadrant[4], count = 0;
  for (std::uint32_t c = 0; c < 4; ++c)
    if (bounds[c + 1] > bounds[c]) quadrant[count++] = c;
  nodes_.resize(nodes_.size() + count);
  nodes_[index].first_child = first_child;
  nodes_[index].child_count = count;
  for (std::uint32_t k = 0; k < count; ++k) {
    nodes_[first_child + k].begin = bounds[quadrant[k]];
    nodes_[first_child + k].end = bounds[quadrant[k] + 1];
    split(first_child + k, level + 1, 4 * prefix + quadrant[k]);
  }
}

void QuadtreeSearch::fit_boxes() {
#pragma omp parallel for schedule(static) if (order_.size() >= min_particles_for_threads)
  for (std::size_t l = 0; l < leaves_.size(); ++l) {
    Node& leaf = nodes_[leaves_[l]];
    leaf.x_min = leaf.y_min = std::numeric_limits<double>::infinity();
    leaf.x_max = leaf.y_max = -std::numeric_limits<double>::infinity();
    leaf.h_max = 0.0;
    for (std::uint32_t k = leaf.begin; k < leaf.end; ++k) {
      leaf.x_min = std::min(leaf.x_min, particles_.x[k]);
      leaf.x_max = std::max(leaf.x_max, particles_.x[k]);
      leaf.y_min = std::min(leaf.y_min, particles_.y[k]);
      leaf.y_max = std::max(leaf.y_max, particles_.y[k]);
      leaf.h_max = std::max(leaf.h_max, particles_.h[k]);
    }
  }
  // Children come after their parent, so a backward sweep sees every child before its parent.
  for (std::size_t index = nodes_.size(); index-- > 0;) {
    Node& node = nodes_[index];
    if (node.child_count == 0) continue;
    const Node* child = nodes_.data() + node.first_child;
    node.x_min = child[0].x_min;
    node.x_max = child[0].x_max;
    node.y_min = child[0].y_min;
    node.y_max = child[0].y_max;
    node.h_max = child[0].h_max;
    for (std::uint32_t c = 1; c < node.child_count; ++c) {
      node.x_min = std::min(node.x_min, child[c].x_min);
      node.x_max = std::max(node.x_max, child[c].x_max);
      node.y_min = std::min(node.y_min, child[c].y_min);
      node.y_max = std::max(node.y_max, child[c].y_max);
      node.h_max = std::max(node.h_max, child[c].h_max);
    }
  }
}

void QuadtreeSearch::collect_near_leaves(const Node& leaf, double support, std::vector<std::uint32_t>& near) const {
  // The leaves that may hold a neighbour of any particle of `leaf`: box-to-box distance against
  // the largest cutoff of the two.
  near.clear();
  std::uint32_t stack[4 * max_depth + 4];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const std::uint32_t index = stack[--top];
    const Node& node = nodes_[index];
    const double gx = gap(node.x_min, node.x_max, leaf.x_min, leaf.x_max);
    const double gy = gap(node.y_min, node.y_max, leaf.y_min, leaf.y_max);
    const double reach = pair_cutoff(leaf.h_max, node.h_max, support);
    if (gx * gx + gy * gy >= reach * reach) continue;
    if (node.child_count == 0) {
      near.push_back(index);
    } else {
      for (std::uint32_t c = 0; c < node.child_count; ++c) stack[top++] = node.first_child + c;
    }
  }
  // By smallest particle index: with the leaves sorted by index inside, the lists then need
  // little sorting when the store is sorted.
  std::sort(near.begin(), near.end(),
            [&](std::uint32_t a, std::uint32_t b) { return order_[nodes_[a].begin] < order_[nodes_[b].begin]; });
}

void QuadtreeSearch::build(const SearchInput& in, NeighbourList& out) {
  validate_search_input(in);
  const std::size_t n = in.x.size();
  compute_keys(in);
  buckets_.sort(bucket_of_, std::size_t{1} << (2 * top_levels_));
  const auto bucket_order = buckets_.order();
  order_.assign(bucket_order.begin(), bucket_order.end());
  nodes_.clear();
  leaves_.clear();
  if (n > 0) {
    nodes_.emplace_back().end = static_cast<std::uint32_t>(n);
    split(0, 0, 0);
  }
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
  for (std::size_t l = 0; l < leaves_.size(); ++l)
    std::sort(order_.begin() + nodes_[leaves_[l]].begin, order_.begin() + nodes_[leaves_[l]].end);
  particles_.gather(in, order_);
  fit_boxes();

  near_leaves_.resize(std::max(near_leaves_.size(), static_cast<std::size_t>(omp_get_max_threads())));
  const double support = in.support;
  csr_.build(
      n, leaves_.size(),
      [&](std::size_t item, CsrBuilder::Writer& writer) {
        const Node& leaf = nodes_[leaves_[item]];
        std::vector<std::uint32_t>& near = near_leaves_[static_cast<std::size_t>(omp_get_thread_num())].nodes;
        collect_near_leaves(leaf, support, near);
        for (std::uint32_t k = leaf.begin; k < leaf.end; ++k) {
          if (!in.lists(order_[k])) {
            writer.close(order_[k]);
            continue;
          }
          const double xi = particles_.x[k], yi = particles_.y[k], hi = particles_.h[k];
          for (const std::uint32_t index : near) {
            const Node& other = nodes_[index];
            const double gx = gap(other.x_min, other.x_max, xi, xi);
            const double gy = gap(other.y_min, other.y_max, yi, yi);
            const double reach = pair_cutoff(hi, other.h_max, support);
            if (gx * gx + gy * gy >= reach * reach) continue;
            std::uint32_t* found = writer.room(other.end - other.begin);
            writer.keep(find_neighbours_in_run(particles_, k, other.begin, other.end, support, found));
          }
          writer.close(order_[k]);
        }
      },
      out);
  out.listed.assign(in.listed.begin(), in.listed.end());
}

}  // namespace sph
