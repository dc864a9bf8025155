#pragma once
// Parallel assembly of a NeighbourList, shared by the backends. A backend splits its search into
// work items (cells, tree leaves, particles) and supplies visit(item, writer), which writes the
// neighbour lists of the item's particles, one list after another, into the thread's Writer.
// The builder then lays the lists out by particle index. Buffers persist between builds, so a
// build at steady state allocates nothing.

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/buffer.hpp"
#include "sph/particles/parallel.hpp"

namespace sph {

class CsrBuilder {
 public:
  // One thread's lists, in the order it closed them. Aligned to a cache line: the writers of
  // different threads must not share one.
  class alignas(64) Writer {
   public:
    // Room for up to `count` more neighbours of the open list, valid until the next room(). A
    // search writes every candidate there, advancing its count only for neighbours (no branch),
    // then keep()s that count.
    std::uint32_t* room(std::size_t count) {
      if (used_ + count > buffer_.size()) buffer_.resize(std::max(2 * buffer_.size(), used_ + count));
      return buffer_.data() + used_;
    }
    void keep(std::size_t count) { used_ += count; }
    // The open list is particle i's: sorts it and opens the next one.
    void close(std::uint32_t i) {
      sort_small(buffer_.data() + list_begin_, buffer_.data() + used_);
      counts_[i] = static_cast<std::uint32_t>(used_ - list_begin_);
      closed_.push_back(i);
      list_begin_ = used_;
    }

   private:
    friend class CsrBuilder;
    void reset(std::uint32_t* counts) {
      counts_ = counts;
      closed_.clear();
      used_ = list_begin_ = 0;
    }

    std::vector<std::uint32_t> buffer_;  // used as raw storage: grows, never shrinks
    std::vector<std::uint32_t> closed_;  // the particle of each list in buffer_
    std::size_t used_ = 0, list_begin_ = 0;
    std::uint32_t* counts_ = nullptr;    // by particle index, shared by all writers
  };

  // Builds the lists of particles 0..n-1. visit(item, writer) is called once for each item in
  // 0..items-1, in parallel; between them they must close every particle's list exactly once.
  template <class Visit>
  void build(std::size_t n, std::size_t items, Visit&& visit, NeighbourList& out) {
    counts_.resize(n);
    const std::size_t max_threads = static_cast<std::size_t>(omp_get_max_threads());
    if (writers_.size() < max_threads) writers_.resize(max_threads);
    for (Writer& w : writers_) w.reset(counts_.data());
    // Items are dealt round-robin in chunks of neighbouring items: each thread gets some of every
    // part of the domain, which balances uneven distributions, and the same items on every
    // build, so its buffer stops growing once it has held its share.
    const std::size_t chunk = std::max<std::size_t>(1, items / (64 * max_threads));

#pragma omp parallel if (n >= min_particles_for_threads)
    {
      Writer& writer = writers_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static, chunk)
      for (std::size_t item = 0; item < items; ++item) visit(item, writer);
    }

    out.offsets.resize(n + 1);
    out.offsets[0] = 0;
    for (std::size_t i = 0; i < n; ++i) out.offsets[i + 1] = out.offsets[i] + counts_[i];
    resize_with_headroom(out.indices, out.offsets[n]);

#pragma omp parallel for schedule(static, 1) if (n >= min_particles_for_threads)
    for (std::size_t t = 0; t < writers_.size(); ++t) {
      const std::uint32_t* list = writers_[t].buffer_.data();
      for (const std::uint32_t i : writers_[t].closed_) {
        std::copy_n(list, counts_[i], out.indices.data() + out.offsets[i]);
        list += counts_[i];
      }
    }
  }

 private:
  // Lists from a cell-sorted store come out sorted, or as a few sorted runs, which insertion sort
  // handles in near-linear time. Other lists are close to random: there a rank sort (each value
  // goes to the place given by the count of smaller ones; the values are distinct) is 1.2 to 2
  // times faster, having no data-dependent branch, while insertion sort mispredicts about once
  // per element. The count of descending steps tells the two cases apart; the threshold (one per
  // four values) was the best of those tried on recorded quadtree and linked-cell lists.
  static void sort_small(std::uint32_t* first, std::uint32_t* last) {
    const std::ptrdiff_t n = last - first;
    std::ptrdiff_t descents = 0;
    for (std::ptrdiff_t a = 1; a < n; ++a) descents += first[a] < first[a - 1];
    if (descents == 0) return;
    constexpr std::ptrdiff_t rank_sort_max = 64;
    if (n > rank_sort_max) {
      std::sort(first, last);
    } else if (4 * descents <= n) {
      for (std::uint32_t* a = first + 1; a < last; ++a) {
        const std::uint32_t v = *a;
        std::uint32_t* b = a;
        for (; b > first && *(b - 1) > v; --b) *b = *(b - 1);
        *b = v;
      }
    } else {
      std::uint32_t sorted[rank_sort_max];
      for (std::ptrdiff_t a = 0; a < n; ++a) {
        std::ptrdiff_t rank = 0;
        for (std::ptrdiff_t b = 0; b < n; ++b) rank += first[b] < first[a];
        sorted[rank] = first[a];
      }
      std::copy(sorted, sorted + n, first);
    }
  }

  std::vector<Writer> writers_;        // one per thread
  std::vector<std::uint32_t> counts_;  // list length by particle index
};

}  // namespace sph
