#include "sph/refinement/refinement.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "sph/io/archive.hpp"
#include "sph/particles/parallel.hpp"

namespace sph {

namespace {

// The corners of the square stencil, in units of half its side.
constexpr std::array<std::array<double, 2>, 4> corners{{{-1.0, -1.0}, {1.0, -1.0}, {-1.0, 1.0}, {1.0, 1.0}}};

}  // namespace

// Block-wise ranks of the flagged items, the same on any thread count: each thread counts its
// contiguous block, a prefix sum over the blocks, then each block numbers its items in order.
// Returns the number flagged; parents_[rank] = item.
std::size_t Refinement::rank_flagged(std::span<const std::uint8_t> flag) {
  const std::size_t n = flag.size();
  const int threads = n >= min_particles_for_threads ? omp_get_max_threads() : 1;
  std::vector<std::size_t>& block_start = block_start_;
  std::vector<std::uint32_t>& parents = parents_;
  block_start.assign(static_cast<std::size_t>(threads) + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    const std::size_t team = static_cast<std::size_t>(omp_get_num_threads()), t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t i0 = n * t / team, i1 = n * (t + 1) / team;
    std::size_t count = 0;
    for (std::size_t i = i0; i < i1; ++i) count += flag[i];
    block_start[t + 1] = count;
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t b = 0; b < team; ++b) block_start[b + 1] += block_start[b];
      parents.resize(block_start[team]);
    }
    std::size_t rank = block_start[t];
    for (std::size_t i = i0; i < i1; ++i)
      if (flag[i]) parents[rank++] = static_cast<std::uint32_t>(i);
  }
  return parents.size();
}

Refinement::Refinement(RefinementOptions options, Kernel kernel, double rho0, Periodicity periodicity,
                       std::function<bool(double, double)> inside_domain)
    : options_(std::move(options)),
      kernel_(kernel),
      support_(kernel_support(kernel)),
      rho0_(rho0),
      periodicity_(periodicity),
      inside_domain_(std::move(inside_domain)) {}

void Refinement::separation(const ParticleStore& s, std::size_t i, std::size_t j, double& dx, double& dy) const {
  dx = s.x[i] - s.x[j];
  dy = s.y[i] - s.y[j];
  if (periodicity_.lx > 0.0) dx = minimum_image(dx, periodicity_.lx);
  if (periodicity_.ly > 0.0) dy = minimum_image(dy, periodicity_.ly);
}

bool Refinement::in_zone(double x, double y) const {
  return std::any_of(options_.zones.begin(), options_.zones.end(), [&](const Shape& z) { return contains(z, {x, y}); });
}

// In a zone, or within `margin` of one (tested at eight points around).
bool Refinement::near_zone(double x, double y, double margin) const {
  if (in_zone(x, y)) return true;
  for (int k = 0; k < 8; ++k) {
    const double angle = k * std::numbers::pi / 4.0;
    if (in_zone(x + margin * std::cos(angle), y + margin * std::sin(angle))) return true;
  }
  return false;
}

// |grad v|_F, grad v = sum_j V_j (v_j - v_i) (x) grad_i W_ij.
double Refinement::velocity_gradient(const ParticleStore& s, const NeighbourList& list, std::size_t i) const {
  return std::visit(
      [&](const auto& kernel) {
        double g[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
        for (const std::uint32_t j : list.of(i)) {
          double dx, dy;
          separation(s, i, j, dx, dy);
          const double F = kernel.grad_factor(std::hypot(dx, dy), 0.5 * (s.h[i] + s.h[j])) * s.m[j] / s.rho[j];
          const double dv[2] = {s.vx[j] - s.vx[i], s.vy[j] - s.vy[i]};
          for (int a = 0; a < 2; ++a) {
            g[a][0] += dv[a] * F * dx;
            g[a][1] += dv[a] * F * dy;
          }
        }
        return std::sqrt(g[0][0] * g[0][0] + g[0][1] * g[0][1] + g[1][0] * g[1][0] + g[1][1] * g[1][1]);
      },
      kernel_);
}

bool Refinement::wants_refinement(const ParticleStore& s, const NeighbourList& list, std::size_t i) const {
  return in_zone(s.x[i], s.y[i]) ||
         (options_.min_neighbours > 0 && list.of(i).size() < static_cast<std::size_t>(options_.min_neighbours)) ||
         (options_.velocity_gradient > 0.0 && velocity_gradient(s, list, i) > options_.velocity_gradient);
}

bool Refinement::daughters_fit(const ParticleStore& s, const NeighbourList& list, std::size_t i) const {
  const double a = 0.5 * options_.eta * particle_spacing(s.m[i], rho0_);
  for (const auto& c : corners) {
    const double ox = a * c[0], oy = a * c[1];
    if (!inside_domain_(s.x[i] + ox, s.y[i] + oy)) return false;
    for (const std::uint32_t j : list.of(i)) {
      if (s.kind[j] == ParticleKind::fluid) continue;
      double dx, dy;  // from wall particle j to the daughter
      separation(s, i, j, dx, dy);
      dx += ox;
      dy += oy;
      const double r = particle_spacing(s.m[j], rho0_) / std::numbers::sqrt2;
      if (dx * dx + dy * dy < r * r) return false;
    }
  }
  return true;
}

void Refinement::persist(io::Archive& archive) {
  archive.section("refinement");
  archive.value(parent_of_);
}

std::size_t Refinement::split(ParticleStore& s, const NeighbourList& list) {
  const std::size_t n = s.size();
  refine_.assign(n, 0);
  split_.assign(n, 0);
  parallel_for_particles(n, [&](std::size_t i) {
    if (s.kind[i] != ParticleKind::fluid || !wants_refinement(s, list, i)) return;
    refine_[i] = 1;
    split_[i] = s.level[i] < options_.max_level && daughters_fit(s, list, i);
  });
  const std::size_t count = rank_flagged(split_);
  if (count == 0) return 0;

  // Daughters 1-3 are whole copies of the parent, appended in the parents' order.
  copies_.resize(3 * count);
  for (std::size_t r = 0; r < count; ++r) std::fill_n(copies_.begin() + 3 * r, 3, parents_[r]);
  const std::size_t first_copy = s.append_copies(copies_);
  const std::uint64_t first_id = s.take_ids(4 * count, 4);  // siblings share id / 4
  if (options_.merge)
    for (std::size_t r = 0; r < count; ++r) parent_of_[first_id / 4 + r] = s.id[parents_[r]];
  const bool has_h0 = s.enabled(OptionalField::reference_smoothing_length);
  const bool has_h_half = s.enabled(OptionalField::staggered_smoothing_length);
  const double alpha = options_.alpha;
  parallel_for_particles(count, [&](std::size_t r) {
    const std::size_t parent = parents_[r];
    const double x = s.x[parent], y = s.y[parent];
    const double a = 0.5 * options_.eta * particle_spacing(s.m[parent], rho0_);
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t d = k == 0 ? parent : first_copy + 3 * r + (k - 1);
      s.x[d] = x + a * corners[k][0];
      s.y[d] = y + a * corners[k][1];
      s.m[d] *= 0.25;
      s.h[d] *= alpha;
      if (has_h0) s.h0[d] *= alpha;
      if (has_h_half) s.h_half[d] *= alpha;
      s.level[d] = static_cast<std::uint8_t>(s.level[d] + 1);
      s.id[d] = first_id + 4 * r + k;
    }
  });
  return count;
}

std::size_t Refinement::merge(ParticleStore& s, const NeighbourList& list) {
  if (!options_.merge) return 0;
  const std::size_t listed = list.size(), n = s.size();
  // Candidates: fluid particles of the list, finer than level 0, not split this step, that no
  // criterion wants finer and that are away from every zone (a margin of two parent spacings, so
  // that a merged particle does not split again at once).
  siblings_.clear();
  for (std::size_t i = 0; i < std::min(listed, refine_.size()); ++i) {
    if (refine_[i] || split_[i] || s.kind[i] != ParticleKind::fluid || s.level[i] == 0) continue;
    if (near_zone(s.x[i], s.y[i], 4.0 * particle_spacing(s.m[i], rho0_))) continue;
    siblings_.emplace_back(s.id[i] / 4, static_cast<std::uint32_t>(i));
  }
  std::sort(siblings_.begin(), siblings_.end());
  removed_.assign(n, 0);
  std::size_t groups = 0;
  for (std::size_t first = 0; first + 3 < siblings_.size();) {
    const std::uint64_t group = siblings_[first].first;
    std::size_t last = first;
    while (last < siblings_.size() && siblings_[last].first == group) ++last;
    const auto parent = parent_of_.find(group);
    if (last - first != 4 || parent == parent_of_.end()) {
      first = last;
      continue;
    }
    std::array<std::size_t, 4> k4;
    for (std::size_t k = 0; k < 4; ++k) k4[k] = siblings_[first + k].second;
    first = last;
    const std::size_t i = k4[0];  // the smallest index keeps the merged particle
    double mass = 0.0, volume = 0.0, cx = 0.0, cy = 0.0;
    for (const std::size_t k : k4) {
      mass += s.m[k];
      volume += s.m[k] / s.rho[k];
      double dx, dy;  // relative to i, across periodic axes
      separation(s, k, i, dx, dy);
      cx += s.m[k] * dx;
      cy += s.m[k] * dy;
    }
    cx /= mass;
    cy /= mass;
    // Still together: every sibling within the parent's spacing of their centre.
    const double reach = 2.0 * particle_spacing(s.m[i], rho0_);
    const bool together = std::all_of(k4.begin(), k4.end(), [&](std::size_t k) {
      double dx, dy;
      separation(s, k, i, dx, dy);
      return (dx - cx) * (dx - cx) + (dy - cy) * (dy - cy) < reach * reach;
    });
    if (!together) continue;
    s.for_each_field([&](std::string_view name, auto& values) {
      using T = typename std::remove_reference_t<decltype(values)>::value_type;
      if constexpr (std::is_same_v<T, double>) {
        if (name == "x" || name == "y" || name == "m") return;
        double mean = 0.0;
        for (const std::size_t k : k4) mean += s.m[k] * values[k];
        values[i] = mean / mass;
      }
    });
    s.x[i] += cx;
    s.y[i] += cy;
    s.m[i] = mass;
    s.rho[i] = mass / volume;
    s.h[i] /= options_.alpha;
    if (s.enabled(OptionalField::reference_smoothing_length)) s.h0[i] /= options_.alpha;
    if (s.enabled(OptionalField::staggered_smoothing_length)) s.h_half[i] /= options_.alpha;
    s.level[i] = static_cast<std::uint8_t>(s.level[i] - 1);
    s.id[i] = parent->second;
    parent_of_.erase(parent);
    for (std::size_t k = 1; k < 4; ++k) removed_[k4[k]] = 1;
    ++groups;
  }
  if (groups > 0) s.remove_if_flagged(removed_);
  return groups;
}

}  // namespace sph
