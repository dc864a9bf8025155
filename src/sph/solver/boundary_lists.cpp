#include "sph/solver/boundary_lists.hpp"

#include <omp.h>

#include "sph/particles/buffer.hpp"
#include "sph/particles/parallel.hpp"

namespace sph {

void drop_boundary_pairs(const ParticleStore& s, NeighbourList& list) {
  const std::size_t n = list.size();
#pragma omp parallel for schedule(static) if (n >= min_particles_for_threads)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] == ParticleKind::fluid) continue;
    std::uint32_t* const neighbours = list.indices.data() + list.first[i];
    std::uint32_t kept = 0;
    for (std::uint32_t k = 0; k < list.count[i]; ++k)
      if (s.kind[neighbours[k]] == ParticleKind::fluid) neighbours[kept++] = neighbours[k];
    list.count[i] = kept;
  }
  list.count_pairs();
}

const std::vector<std::uint8_t>& BoundaryLists::fluid(const ParticleStore& s) {
  const std::size_t n = s.size();
  fluid_.resize(n);
  parallel_for_particles(n, [&](std::size_t i) { fluid_[i] = s.kind[i] == ParticleKind::fluid; });
  return fluid_;
}

void BoundaryLists::complete(const ParticleStore& s, NeighbourList& list) {
  const std::size_t n = list.size();
  const std::size_t threads = static_cast<std::size_t>(omp_get_max_threads());
  if (found_.size() < threads) {
    found_.resize(threads);
    found_count_.resize(threads);
  }
  std::size_t parts = 1;
  // Each thread the fluid of a contiguous range, so that its finds, and the threads' one after
  // another, are in rising i.
#pragma omp parallel if (n >= min_particles_for_threads)
  {
    const auto part = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
    parts = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t begin = n * part / parts, end = n * (part + 1) / parts;
    std::vector<std::uint64_t>& found = found_[part];
    // Every pair written, the count advanced for a boundary neighbour: no branch to mispredict on
    // the few pairs that are boundary ones. The buffer holds the finds and one list more, not
    // every pair (8 B a pair, as much as the rest of the lists).
    std::size_t count = 0;
    for (std::size_t i = begin; i < end; ++i) {
      if (found.size() < count + list.count[i]) found.resize(2 * (count + list.count[i]));
      for (const std::uint32_t j : list.of(i)) {
        found[count] = std::uint64_t{j} << 32 | i;
        count += s.kind[j] != ParticleKind::fluid;
      }
    }
    found_count_[part] = count;
  }
  // The boundary lists after the search's slots: counted, laid out, filled.
  for (std::size_t t = 0; t < parts; ++t)
    for (std::size_t k = 0; k < found_count_[t]; ++k) ++list.count[found_[t][k] >> 32];
  std::size_t slot = list.indices.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (s.kind[j] == ParticleKind::fluid) continue;
    list.first[j] = slot;
    slot += list.count[j];
    list.count[j] = 0;
  }
  resize_with_headroom(list.indices, slot);
  for (std::size_t t = 0; t < parts; ++t)
    for (std::size_t k = 0; k < found_count_[t]; ++k) {
      const std::uint64_t f = found_[t][k];
      const std::size_t j = f >> 32;
      list.indices[list.first[j] + list.count[j]++] = static_cast<std::uint32_t>(f);
    }
  list.listed.clear();
  list.count_pairs();
}

}  // namespace sph
