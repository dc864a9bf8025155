#pragma once
// Parallel assembly of a NeighbourList, shared by the backends. A backend supplies the order in
// which to visit particles (its spatial order, for locality) and a function that appends one
// particle's neighbours to a buffer; the builder sorts each particle's neighbours, then lays the
// lists out by particle index. Buffers persist between builds, so a build at steady state
// allocates nothing.

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"

namespace sph {

class CsrBuilder {
 public:
  // find(i, buffer) appends the neighbours of particle i, in any order, to `buffer`.
  // `order` must be a permutation of 0..n-1.
  template <class Find>
  void build(std::span<const std::uint32_t> order, Find&& find, NeighbourList& out) {
    const std::size_t n = order.size();
    count_.resize(n);
    segment_start_.resize(n);
    const int max_threads = omp_get_max_threads();
    if (thread_buffers_.size() < static_cast<std::size_t>(max_threads)) thread_buffers_.resize(max_threads);
    int threads_used = 1;

#pragma omp parallel
    {
      const int t = omp_get_thread_num();
      const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
#pragma omp single
      threads_used = static_cast<int>(threads);
      std::vector<std::uint32_t>& buffer = thread_buffers_[t];
      buffer.clear();
      const std::size_t k0 = n * t / threads, k1 = n * (t + 1) / threads;
      for (std::size_t k = k0; k < k1; ++k) {
        const std::uint32_t i = order[k];
        const std::size_t start = buffer.size();
        find(i, buffer);
        sort_small(buffer.data() + start, buffer.data() + buffer.size());
        segment_start_[k] = start;
        count_[i] = static_cast<std::uint32_t>(buffer.size() - start);
      }
    }

    out.offsets.resize(n + 1);
    out.offsets[0] = 0;
    for (std::size_t i = 0; i < n; ++i) out.offsets[i + 1] = out.offsets[i] + count_[i];
    out.indices.resize(out.offsets[n]);

    // Each thread's segments are copied by one task, so this works whatever team size we get.
    const std::size_t segments = static_cast<std::size_t>(threads_used);
#pragma omp parallel for schedule(static, 1)
    for (std::size_t t = 0; t < segments; ++t) {
      const std::uint32_t* buffer = thread_buffers_[t].data();
      const std::size_t k0 = n * t / segments, k1 = n * (t + 1) / segments;
      for (std::size_t k = k0; k < k1; ++k) {
        const std::uint32_t i = order[k];
        if (count_[i] == 0) continue;
        std::memcpy(out.indices.data() + out.offsets[i], buffer + segment_start_[k],
                    count_[i] * sizeof(std::uint32_t));
      }
    }
  }

 private:
  // Insertion sort: neighbour lists are short and, for a cell-sorted store, already in order.
  static void sort_small(std::uint32_t* first, std::uint32_t* last) {
    if (last - first > 64) {
      std::sort(first, last);
      return;
    }
    for (std::uint32_t* a = first + 1; a < last; ++a) {
      const std::uint32_t v = *a;
      std::uint32_t* b = a;
      for (; b > first && *(b - 1) > v; --b) *b = *(b - 1);
      *b = v;
    }
  }

  std::vector<std::vector<std::uint32_t>> thread_buffers_;
  std::vector<std::size_t> segment_start_;  // by visit position k
  std::vector<std::uint32_t> count_;        // by particle index i
};

}  // namespace sph
