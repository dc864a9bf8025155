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
// A particle is split when it is in a refinement zone, within a distance of the free surface
// (fluid whose kernel sum sum_j m_j/rho_j W_ij, self included, falls below 0.85: the kernel reaches
// out of the water), of a wall or outflow particle, or of a named region (an outlet's or a plate's
// rectangle, a segment wall's band), has fewer neighbours than asked, or its velocity gradient
// |grad v| (Frobenius norm, the SPH sum with its neighbours) exceeds a threshold, and is below
// the maximum level. It is not split when a daughter would land in a wall:
// within s_j / sqrt(2) (the circle around its lattice cell) of a boundary particle j of spacing s_j,
// or outside the domain; the mass stays exact because the parent stays whole.
//
// Beyond the paper, merging (an option): the four daughters of one split, when all four are still
// there, outside every zone by a margin, no longer asked for by the other criteria with their
// distances and the velocity gradient's threshold relaxed by (1 + hysteresis) (so that a particle
// at a criterion's edge does not split and merge back and forth), and within their parent's
// spacing of their centre,
// coalesce back into their parent (its id, level l - 1) at their centre of mass, with their total
// mass and momentum (Vacondio et al. 2013 coalesce a pair the same way; merging siblings keeps the
// level ladder m_l = m_0 / 4^l), rho = m / sum (m_k / rho_k) (their volume), h = mean h_k / alpha,
// every other field their mass-weighted mean.
//
// A graded smoothing length (Vacondio et al. 2013, 2016 smooth h across a resolution change): a
// jump of h at a zone's edge, with the pair kernel at the mean h of the two, breaks the kernel's
// consistency there (sum_j V_j grad W_ij is no longer zero) and drives a current through water at
// rest. So h falls from the coarse value to the fine one over a band of `transition` spacings of
// the coarser particles, on the fine side: each fluid particle's h is the larger of its level's
// own, h_unsplit alpha^level, and h_j - lambda r_ij over its neighbours j (walls included, whose h
// is the unsplit one), with lambda = (1 - alpha) (h/dp) / transition, so that h drops by one
// level's (1 - alpha) h over the band. The field is brought up to date each step by a Jacobi sweep
// over the neighbours (particles move a fraction of a spacing a step), and the pair terms stay
// those of the mean h: symmetric, so momentum is conserved to round-off.
//
// Both are deterministic: a split counts per thread, takes a prefix sum, grows the store once and
// fills in parallel (daughter 0 takes the parent's place, 1-3 are appended in the parents' order);
// the daughters' ids are 4g .. 4g + 3, g numbering the split particles in the order of their ids
// (so that processes agree on them); merging picks its groups in the order of their ids, and the
// first daughter (id 4g) keeps the merged particle.

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "sph/geometry/shapes.hpp"
#include "sph/kernels/kernels.hpp"
#include "sph/neighbours/neighbour_list.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/particles/cell_grid.hpp"
#include "sph/particles/own_particles.hpp"
#include "sph/particles/particle_store.hpp"

namespace sph {

namespace io {
class Archive;
}

// A region to refine near: fluid within `distance` [m] of it (inside it too) is split.
struct NearRegion {
  std::string name;  // the outlet, wall or opening it is, for messages
  Shape region;
  double distance = 0.0;
};

struct RefinementOptions {
  std::vector<Shape> zones;        // fluid particles inside any of these are split
  double near_surface = 0.0;       // fluid within this distance [m] of the free surface is split (0: off)
  double near_walls = 0.0;         // ... of a wall or outflow particle (0: off)
  std::vector<NearRegion> near;    // ... of these regions
  double hysteresis = 0.5;         // merging waits until the criteria are (1 + this) past their thresholds
  int min_neighbours = 0;          // a particle with fewer neighbours is split (0: off)
  double velocity_gradient = 0.0;  // a particle with a larger |grad v| [1/s] is split (0: off)
  int max_level = 1;
  double eta = 0.5, alpha = 0.5;   // the square's side in units of d, and h_k / h_i
  bool merge = false;
  // The band h falls over, in spacings of the coarser particles (0: h jumps at a split; a scene's
  // default is default_transition).
  double transition = 0.0;
  // Set from the scene: the smoothing length of an unsplit particle, and h / dp.
  double unsplit_h = 0.0, h_over_dp = 1.3;
  // Which field the band grades: the reference h0 that a smoothing-length form (24), (27) scales,
  // or h itself (h fixed).
  bool grades_reference = false;
};

inline constexpr double default_transition = 12.0;

class Refinement {
 public:
  // `inside_domain(x, y)`: where a daughter may be; `periodicity`: for the separations.
  Refinement(RefinementOptions options, Kernel kernel, double rho0, Periodicity periodicity,
             std::function<bool(double, double)> inside_domain);

  // Splits every selected particle; the neighbours are those of the current positions. Returns
  // the number of particles split. Over processes (`own`) each process chooses its own particles
  // and splits its halo's copies as their owners chose; the daughters are appended (own ones
  // first), and place_daughters() puts the own ones before the halo once merge() is done.
  std::size_t split(ParticleStore& store, const NeighbourList& neighbours, OwnParticles& own);
  std::size_t split(ParticleStore& store, const NeighbourList& neighbours);
  // Merges groups of four (when the option is on); returns the number of groups merged. The
  // neighbours must be those of the particles as they were before this step's split (new daughters
  // are never merged in the step they are made). Over processes a group is chosen by the owner of
  // its first daughter (id 4g, which keeps the merged particle) and merged wherever its members are.
  std::size_t merge(ParticleStore& store, const NeighbourList& neighbours, OwnParticles& own);
  std::size_t merge(ParticleStore& store, const NeighbourList& neighbours);
  // The own daughters of the last split before the halo (nothing without one); own.count follows.
  void place_daughters(ParticleStore& store, OwnParticles& own);
  // How far from a particle its choice reads the others: the distance criteria (relaxed for
  // merging), the surface's kernel sums around the points they measure from, and the siblings of a
  // group, at smoothing length h.
  double reach(double h) const;

  const RefinementOptions& options() const { return options_; }
  // The graded smoothing length: `sweeps` Jacobi sweeps over the neighbours (one a step; more
  // when the band is first laid). Nothing without a transition band.
  void grade_smoothing_length(ParticleStore& store, const NeighbourList& neighbours, int sweeps = 1);

  // The sibling sets still open for merging: (id / 4 of the daughters, the parent's id).
  const std::unordered_map<std::uint64_t, std::uint64_t>& parents() const { return parent_of_; }
  // The parents of the sibling sets (a checkpoint's part: merging restores them).
  void persist(io::Archive& archive);

 private:
  // Whether a criterion asks for particle i to be finer (whatever its level), with the distances
  // and the velocity gradient's threshold as given (relax = 1) or relaxed for merging.
  bool wants_refinement(const ParticleStore& s, const NeighbourList& list, std::size_t i, double relax) const;
  // The sources the distance criteria measure from, for this step: the free surface's fluid and
  // the boundary particles.
  void find_sources(const ParticleStore& s, const NeighbourList& list);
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

  // Points, binned so that "is one within d of (x, y)?" looks at 3 x 3 cells.
  class NearPoints {
   public:
    void build(std::vector<double> x, std::vector<double> y, double d);
    bool within(double x, double y, double d) const;

   private:
    std::vector<double> x_, y_;
    CellGrid grid_;
  };
  NearPoints surface_, boundary_;
  std::vector<std::uint8_t> surface_flag_;  // by particle: at the free surface
  std::vector<std::uint8_t> refine_, keep_, split_, removed_;  // by particle
  std::vector<double> graded_;                           // by particle: the band's next h
  std::vector<std::uint32_t> parents_, copies_;
  std::vector<std::size_t> block_start_;
  // The parent's id of each set of siblings, by their id / 4 (the ids of one split's daughters are
  // 4g .. 4g + 3), so that merging restores the parent and its own siblings can merge in turn.
  std::unordered_map<std::uint64_t, std::uint64_t> parent_of_;
  // A group of siblings' mass, volume and centre of mass (relative to its first member).
  struct Group {
    double mass, volume, cx, cy;
  };
  Group centre_of(const ParticleStore& store, const std::array<std::size_t, 4>& siblings) const;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> siblings_;  // (id, index) of the candidates, then of every daughter
  std::size_t own_daughters_ = 0, daughters_ = 0;                  // appended by the last split: own, and all
};

}  // namespace sph
