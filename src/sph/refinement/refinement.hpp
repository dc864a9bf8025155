#pragma once
// Particle refinement by splitting, the paper's fourth method (Fig. 2; Lopez & Roose): a fluid
// particle i at level l is replaced by 4 daughters k at the corners of a square of side eta d_i
// centred on it,
//   h_k = alpha h_i,  m_k = m_i / 4,  v_k = v_i,  rho_k = rho_i,  l_k = l_i + 1,
// every other field inherited, each with a new id. The paper defines d with the initial spacing;
// here d_i is the particle's own spacing sqrt(m_i / rho0) (particle_spacing), the initial spacing
// for a particle never split and half its parent's for a daughter, so that every level splits
// into the same pattern at its own scale.
//
// A particle is split when it is in a refinement zone, has fewer neighbours than asked, or its
// velocity gradient |grad v| (Frobenius norm, the SPH sum with its neighbours) exceeds a
// threshold, and is below the maximum level. It is not split when a daughter would land in a wall:
// within s_j / sqrt(2) (the circle around its lattice cell) of a boundary particle j of spacing s_j,
// or outside the domain; the mass stays exact because the parent stays whole.
//
// Beyond the paper, merging (an option): the four daughters of one split, when all four are still
// there, outside every zone by a margin, and within their parent's spacing of their centre,
// coalesce back into their parent (its id, level l - 1) at their centre of mass, with their total
// mass and momentum (Vacondio et al. 2013 coalesce a pair the same way; merging siblings keeps the
// level ladder m_l = m_0 / 4^l), rho = m / sum (m_k / rho_k) (their volume), h = mean h_k / alpha,
// every other field their mass-weighted mean.
//
// Both are deterministic: a split counts per thread, takes a prefix sum, grows the store once and
// fills in parallel (daughter 0 takes the parent's place, 1-3 are appended in the parents' order);
// merging picks its groups in index order.

#include <cstddef>
#include <functional>
#include <unordered_map>
#include <vector>

#include "sph/geometry/shapes.hpp"
#include "sph/kernels/kernels.hpp"
#include "sph/neighbours/neighbour_list.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/particles/particle_store.hpp"

namespace sph {

namespace io {
class Archive;
}

struct RefinementOptions {
  std::vector<Shape> zones;        // fluid particles inside any of these are split
  int min_neighbours = 0;          // a particle with fewer neighbours is split (0: off)
  double velocity_gradient = 0.0;  // a particle with a larger |grad v| [1/s] is split (0: off)
  int max_level = 1;
  double eta = 0.5, alpha = 0.5;   // the square's side in units of d, and h_k / h_i
  bool merge = false;
};

class Refinement {
 public:
  // `inside_domain(x, y)`: where a daughter may be; `periodicity`: for the separations.
  Refinement(RefinementOptions options, Kernel kernel, double rho0, Periodicity periodicity,
             std::function<bool(double, double)> inside_domain);

  // Splits every selected particle; the neighbours are those of the current positions. Returns
  // the number of particles split.
  std::size_t split(ParticleStore& store, const NeighbourList& neighbours);
  // Merges groups of four (when the option is on); returns the number of groups merged. The
  // neighbours must be those of the particles as they were before this step's split (new daughters
  // are never merged in the step they are made).
  std::size_t merge(ParticleStore& store, const NeighbourList& neighbours);

  const RefinementOptions& options() const { return options_; }
  // The sibling sets still open for merging: (id / 4 of the daughters, the parent's id).
  const std::unordered_map<std::uint64_t, std::uint64_t>& parents() const { return parent_of_; }
  // The parents of the sibling sets (a checkpoint's part: merging restores them).
  void persist(io::Archive& archive);

 private:
  // Whether a criterion asks for particle i to be finer (whatever its level).
  bool wants_refinement(const ParticleStore& s, const NeighbourList& list, std::size_t i) const;
  bool in_zone(double x, double y) const;
  bool near_zone(double x, double y, double margin) const;
  double velocity_gradient(const ParticleStore& s, const NeighbourList& list, std::size_t i) const;
  bool daughters_fit(const ParticleStore& s, const NeighbourList& list, std::size_t i) const;
  void separation(const ParticleStore& s, std::size_t i, std::size_t j, double& dx, double& dy) const;

  RefinementOptions options_;
  Kernel kernel_;
  double support_;
  double rho0_;
  Periodicity periodicity_;
  std::function<bool(double, double)> inside_domain_;
  std::size_t rank_flagged(std::span<const std::uint8_t> flag);  // fills parents_

  std::vector<std::uint8_t> refine_, split_, removed_;  // by particle
  std::vector<std::uint32_t> parents_, copies_;
  std::vector<std::size_t> block_start_;
  // The parent's id of each set of siblings, by their id / 4 (the ids of one split's daughters are
  // 4g .. 4g + 3), so that merging restores the parent and its own siblings can merge in turn.
  std::unordered_map<std::uint64_t, std::uint64_t> parent_of_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> siblings_;  // (id / 4, index) of the candidates
};

}  // namespace sph
