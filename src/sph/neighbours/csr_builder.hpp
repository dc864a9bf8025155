#pragma once
// Parallel assembly of a NeighbourList, shared by the backends. A backend splits its search into
// work items (cells, tree leaves, particles) and supplies visit(item, writer), which writes the
// neighbour lists of the item's particles, one list after another, through the thread's Writer.
// Each thread writes straight into its own region of the list's slots, sized from the most it wrote
// at a build plus headroom: no per-thread copy to lay out afterwards (that copy was as large
// as the list, 87 B a particle of a dam break). A thread that outgrows its region (the first
// build, a compressing flow, a change of thread count) makes the build run again with regions
// sized by what each thread needed. Buffers persist, so a build at steady state allocates nothing.

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/neighbours/neighbour_list.hpp"
#include "sph/particles/parallel.hpp"

namespace sph {

class CsrBuilder {
 public:
  // One thread's writes into its region. Aligned to a cache line: the writers of different
  // threads must not share one.
  class alignas(64) Writer {
   public:
    // Room for up to `count` more neighbours of the open list, valid until keep(). A search
    // writes every candidate there, advancing its count only for neighbours (no branch), then
    // keep()s that count. Candidates that would run past the region go to a scratch buffer, and
    // the neighbours among them are copied in if they fit.
    std::uint32_t* room(std::size_t count) {
      if (!overflowed_ && used_ + count <= capacity_) return open_ = region_ + used_;
      if (scratch_.size() < count) scratch_.resize(count);
      return open_ = scratch_.data();
    }
    void keep(std::size_t count) {
      if (!overflowed_ && open_ == scratch_.data()) {
        if (used_ + count <= capacity_) {
          std::copy_n(scratch_.data(), count, region_ + used_);
        } else {
          overflowed_ = true;  // from here on only counted, for the rerun's region
        }
      }
      used_ += count;
    }
    // The open list is particle i's: sorts it and opens the next one.
    void close(std::uint32_t i) {
      if (!overflowed_) sort_small(region_ + list_begin_, region_ + used_);
      first_[i] = region_begin_ + list_begin_;
      count_[i] = static_cast<std::uint32_t>(used_ - list_begin_);
      list_begin_ = used_;
    }

   private:
    friend class CsrBuilder;
    void reset(NeighbourList& out, std::size_t region_begin) {
      region_ = out.indices.data() + region_begin;
      region_begin_ = region_begin;
      first_ = out.first.data();
      count_ = out.count.data();
      used_ = list_begin_ = 0;
      overflowed_ = false;
    }

    std::size_t capacity_ = 0;              // the region's slots
    std::uint32_t* region_ = nullptr;
    std::size_t region_begin_ = 0;          // its first slot
    std::uint32_t* open_ = nullptr;         // where the last room() pointed
    std::size_t used_ = 0, list_begin_ = 0;
    bool overflowed_ = false;
    std::vector<std::uint32_t> scratch_;    // candidates past the region's end
    std::size_t* first_ = nullptr;          // by particle index, shared by all writers
    std::uint32_t* count_ = nullptr;
  };

  // Builds the lists of particles 0..n-1. visit(item, writer) is called once for each item in
  // 0..items-1, in parallel; between them they must close every particle's list exactly once.
  template <class Visit>
  void build(std::size_t n, std::size_t items, Visit&& visit, NeighbourList& out) {
    out.first.resize(n);
    out.count.resize(n);
    const std::size_t max_threads = static_cast<std::size_t>(omp_get_max_threads());
    if (writers_.size() < max_threads) writers_.resize(max_threads);
    // Items are dealt round-robin in chunks of neighbouring items: each thread gets some of every
    // part of the domain, which balances uneven distributions, and the same items on every
    // build, so that its region's size from the last build fits again.
    const std::size_t chunk = std::max<std::size_t>(1, items / (64 * max_threads));
    bool overflowed = true;
    while (overflowed) {  // twice at most while the thread count holds: the rerun's regions fit
      lay_out_regions(out);
#pragma omp parallel if (n >= min_particles_for_threads)
      {
        Writer& writer = writers_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static, chunk)
        for (std::size_t item = 0; item < items; ++item) visit(item, writer);
      }
      overflowed = false;
      for (Writer& w : writers_) {
        overflowed |= w.overflowed_;
        // A region does not shrink: local time stepping alternates builds of every list with
        // builds of some, and a shrunk region would make the next full build run twice.
        w.capacity_ = w.overflowed_ ? w.used_ : std::max(w.capacity_, w.used_ + w.used_ / 16 + 64);
      }
    }
    out.count_pairs();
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

  // Consecutive regions of the writers' capacities, each from a cache line's boundary.
  void lay_out_regions(NeighbourList& out) {
    constexpr std::size_t line = 64 / sizeof(std::uint32_t);
    std::size_t slots = 0;
    for (const Writer& w : writers_) slots += (w.capacity_ + line - 1) / line * line;
    if (slots > out.indices.capacity()) {  // without copying the old lists; room to grow, untouched
      out.indices.clear();
      out.indices.reserve(slots + slots / 8);
    }
    out.indices.resize(slots);
    std::size_t begin = 0;
    for (Writer& w : writers_) {
      w.reset(out, begin);
      begin += (w.capacity_ + line - 1) / line * line;
    }
  }

  std::vector<Writer> writers_;  // one per thread
};

}  // namespace sph
