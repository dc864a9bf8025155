#include "sph/neighbours/skinned_lists.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "sph/particles/buffer.hpp"
#include "sph/particles/parallel.hpp"

namespace sph {

namespace {

// x_i - x_j at j's image nearest to i: x_j + L where the search's image is (PeriodicSearch forms
// it so), x_j on an open axis (length 0).
double separation(double xi, double xj, double length) {
  if (length == 0.0) return xi - xj;
  const double shift = std::nearbyint((xi - xj) / length);
  return shift == 0.0 ? xi - xj : xi - (xj + shift * length);
}

}  // namespace

bool SkinnedLists::hold(const SearchInput& in, std::span<const std::uint64_t> ids) const {
  const std::size_t n = in.x.size();
  if (n != ids_.size() || n == 0) return false;
  // A pair within its cutoff now was within it plus |dr_i| + |dr_j| + support/2 (dh_i + dh_j)
  // (dh: the growth of h) at the search, and the candidates reach (1 + skin) times the cutoff
  // there, at least the cutoff plus 2 reach_: each particle may use reach_ of that.
  const double limit = reach_ * reach_, half_support = 0.5 * in.support;
  bool moved = false;
#pragma omp parallel for reduction(|| : moved) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = separation(in.x[i], x_[i], periodicity_.lx), dy = separation(in.y[i], y_[i], periodicity_.ly);
    const double d2 = dx * dx + dy * dy, grown = in.h[i] - h_[i];
    const bool within = grown > 0.0 ? std::sqrt(d2) + half_support * grown <= reach_ : d2 <= limit;
    moved = moved || ids[i] != ids_[i] || !within || !(in.h[i] > 0.0);
  }
  return !moved;
}

void SkinnedLists::searched(const SearchInput& in, std::span<const std::uint64_t> ids) {
  x_.assign(in.x.begin(), in.x.end());
  y_.assign(in.y.begin(), in.y.end());
  h_.assign(in.h.begin(), in.h.end());
  ids_.assign(ids.begin(), ids.end());
  const double h_min = in.h.empty() ? 0.0 : *std::min_element(in.h.begin(), in.h.end());
  // Half the least width, less a part in 10^6 for the rounding of the search's and the filter's
  // squared distances.
  reach_ = 0.5 * skin_ * in.support * h_min * (1.0 - 1e-6);
}

void SkinnedLists::filter(const SearchInput& in, const NeighbourList& candidates, NeighbourList& out) const {
  const double lx = periodicity_.lx, ly = periodicity_.ly;
  const bool periodic = lx > 0.0 || ly > 0.0;
  const std::size_t n = candidates.size();
  out.first.resize(n);
  out.count.resize(n);
  resize_with_headroom(out.indices, candidates.pair_count());
  out.listed.assign(in.listed.begin(), in.listed.end());
#pragma omp parallel if (n >= min_particles_for_threads)
  {
    const auto [begin, end] = candidates.share(static_cast<std::size_t>(omp_get_thread_num()),
                                               static_cast<std::size_t>(omp_get_num_threads()));
    // Each thread's lists one after another from where its particles' candidates would start if
    // they were laid out in order: as compact as a search's. Spread over the candidates' slots,
    // the passes' reads of the lists and of their kernel values would miss the caches.
    const std::size_t block = begin / NeighbourList::block;  // the pairs before it: its work less its particles
    std::size_t slot = candidates.work_before_block[block] - block * NeighbourList::block;
    for (std::size_t i = block * NeighbourList::block; i < begin; ++i) slot += candidates.count[i];
    for (std::size_t i = begin; i < end; ++i) {
      out.first[i] = slot;
      if (!in.lists(i)) {
        out.count[i] = 0;
        continue;
      }
      const double xi = in.x[i], yi = in.y[i], hi = in.h[i];
      const std::uint32_t* from = candidates.indices.data() + candidates.first[i];
      std::uint32_t* to = out.indices.data() + slot;
      std::uint32_t kept = 0;
      if (periodic) {
        for (std::uint32_t k = 0; k < candidates.count[i]; ++k) {
          const std::uint32_t j = from[k];
          to[kept] = j;
          kept += within_support(separation(xi, in.x[j], lx), separation(yi, in.y[j], ly), hi, in.h[j], in.support);
        }
      } else {
        for (std::uint32_t k = 0; k < candidates.count[i]; ++k) {  // every candidate written, no branch
          const std::uint32_t j = from[k];
          to[kept] = j;
          kept += within_support(xi - in.x[j], yi - in.y[j], hi, in.h[j], in.support);
        }
      }
      out.count[i] = kept;
      slot += kept;
    }
  }
  out.count_pairs();
}

}  // namespace sph
