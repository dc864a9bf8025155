#include "sph/neighbours/quadtree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sph {

void QuadtreeSearch::build(const SearchInput& in, NeighbourList& out) {
  validate_search_input(in);
  const std::size_t n = in.x.size();
  nodes_.clear();
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  if (n > 0) {
    double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_min = x_min, y_max = -x_min;
    for (std::size_t i = 0; i < n; ++i) {
      x_min = std::min(x_min, in.x[i]);
      x_max = std::max(x_max, in.x[i]);
      y_min = std::min(y_min, in.y[i]);
      y_max = std::max(y_max, in.y[i]);
    }
    const double half = 0.5 * std::max(x_max - x_min, y_max - y_min);
    nodes_.resize(1);
    fill_node(in, 0, 0, static_cast<std::uint32_t>(n), 0.5 * (x_min + x_max), 0.5 * (y_min + y_max), half, 0);
  }

  const double support = in.support;
  csr_.build(
      order_,
      [&](std::uint32_t i, std::vector<std::uint32_t>& found) {
        const double xi = in.x[i], yi = in.y[i], hi = in.h[i];
        std::uint32_t stack[4 * max_depth + 4];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
          const Node& node = nodes_[stack[--top]];
          // Distance from the particle to the node's box, against the largest cutoff inside it.
          const double dx = std::max({node.x_min - xi, 0.0, xi - node.x_max});
          const double dy = std::max({node.y_min - yi, 0.0, yi - node.y_max});
          const double reach = pair_cutoff(hi, node.h_max, support);
          if (dx * dx + dy * dy >= reach * reach) continue;
          if (node.child_count == 0) {
            for (std::uint32_t k = node.begin; k < node.end; ++k) {
              const std::uint32_t j = order_[k];
              if (j != i && within_support(xi - in.x[j], yi - in.y[j], hi, in.h[j], support)) found.push_back(j);
            }
          } else {
            for (std::uint32_t c = 0; c < node.child_count; ++c) stack[top++] = node.first_child + c;
          }
        }
      },
      out);
}

void QuadtreeSearch::fill_node(const SearchInput& in, std::uint32_t index, std::uint32_t begin,
                               std::uint32_t end, double cx, double cy, double half, int depth) {
  // nodes_ may grow (and move) while the children are filled: work on a copy, store it at the end.
  Node node{};
  node.begin = begin;
  node.end = end;
  if (end - begin > leaf_capacity && depth < max_depth && half > 0.0) {
    // Partition into the quadrants (SW, SE, NW, NE) around the square's centre.
    auto* first = order_.data() + begin;
    auto* last = order_.data() + end;
    auto* mid_y = std::partition(first, last, [&](std::uint32_t j) { return in.y[j] < cy; });
    auto* mid_south = std::partition(first, mid_y, [&](std::uint32_t j) { return in.x[j] < cx; });
    auto* mid_north = std::partition(mid_y, last, [&](std::uint32_t j) { return in.x[j] < cx; });
    const std::uint32_t bounds[5] = {begin, static_cast<std::uint32_t>(mid_south - order_.data()),
                                     static_cast<std::uint32_t>(mid_y - order_.data()),
                                     static_cast<std::uint32_t>(mid_north - order_.data()), end};
    const double q = 0.5 * half;
    const double centres[4][2] = {{cx - q, cy - q}, {cx + q, cy - q}, {cx - q, cy + q}, {cx + q, cy + q}};
    // Children are allocated contiguously, non-empty quadrants only.
    std::uint32_t children[4];
    std::uint32_t count = 0;
    for (int c = 0; c < 4; ++c)
      if (bounds[c + 1] > bounds[c]) children[count++] = static_cast<std::uint32_t>(c);
    node.first_child = static_cast<std::uint32_t>(nodes_.size());
    node.child_count = count;
    nodes_.resize(nodes_.size() + count);
    node.x_min = node.y_min = std::numeric_limits<double>::infinity();
    node.x_max = node.y_max = -std::numeric_limits<double>::infinity();
    node.h_max = 0.0;
    for (std::uint32_t k = 0; k < count; ++k) {
      const int c = static_cast<int>(children[k]);
      fill_node(in, node.first_child + k, bounds[c], bounds[c + 1], centres[c][0], centres[c][1], q, depth + 1);
    }
    for (std::uint32_t k = 0; k < count; ++k) {
      const Node& ch = nodes_[node.first_child + k];
      node.x_min = std::min(node.x_min, ch.x_min);
      node.y_min = std::min(node.y_min, ch.y_min);
      node.x_max = std::max(node.x_max, ch.x_max);
      node.y_max = std::max(node.y_max, ch.y_max);
      node.h_max = std::max(node.h_max, ch.h_max);
    }
  } else {
    node.x_min = node.y_min = std::numeric_limits<double>::infinity();
    node.x_max = node.y_max = -std::numeric_limits<double>::infinity();
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t j = order_[k];
      node.x_min = std::min(node.x_min, in.x[j]);
      node.x_max = std::max(node.x_max, in.x[j]);
      node.y_min = std::min(node.y_min, in.y[j]);
      node.y_max = std::max(node.y_max, in.y[j]);
      node.h_max = std::max(node.h_max, in.h[j]);
    }
  }
  nodes_[index] = node;
}

}  // namespace sph
