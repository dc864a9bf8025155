#pragma once
// Neighbour lists kept over several steps with a skin (Verlet lists). A search with the cutoff
// widened by `skin` of itself finds candidates that hold every pair within the cutoff until some
// particle has moved by half the skin's least width; each step then only filters them. The filter
// decides with within_support on the particles' present positions and h, as every search does, and
// keeps each list's order (sorted by index), so the lists are exactly a fresh search's: the
// passes sum the same terms in the same order. On a periodic axis a pair is taken at its nearest
// image, the one PeriodicSearch finds (the periods are more than twice the largest cutoff), with
// the image's coordinate formed as there, x_j + L.

#include <cstdint>
#include <span>
#include <vector>

#include "sph/neighbours/neighbour_search.hpp"

namespace sph {

class SkinnedLists {
 public:
  SkinnedLists(double skin, Periodicity periodicity) : skin_(skin), periodicity_(periodicity) {}
  double skin() const { return skin_; }
  // The support the candidates are searched with.
  double candidate_support(double support) const { return support * (1.0 + skin_); }

  // Whether the candidates of the last recorded search still hold every pair within `in`'s cutoff:
  // the same particles (ids) in the same places of the store, and none moved by more than half the
  // skin's least width, counting the growth of its h (support/2 a unit of h) as a move.
  bool hold(const SearchInput& in, std::span<const std::uint64_t> ids) const;
  // Records the state a search of the candidates was made on.
  void searched(const SearchInput& in, std::span<const std::uint64_t> ids);
  // `out`: the pairs of `candidates` within `in`'s cutoff, in the candidates' order, for the
  // particles `in` lists (the others' lists empty, as a search leaves them); `candidates` as a
  // search of every particle leaves them (count_pairs done).
  void filter(const SearchInput& in, const NeighbourList& candidates, NeighbourList& out) const;

 private:
  double skin_;
  Periodicity periodicity_;
  std::vector<double> x_, y_, h_;     // at the search
  std::vector<std::uint64_t> ids_;
  double reach_ = 0.0;                // half the skin's least width
};

}  // namespace sph
