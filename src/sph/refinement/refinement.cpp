#include "sph/refinement/refinement.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sph/io/archive.hpp"
#include "sph/particles/parallel.hpp"
#include "sph/particles/particle_transfer.hpp"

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

void Refinement::NearPoints::build(std::vector<double> x, std::vector<double> y, double d) {
  x_ = std::move(x);
  y_ = std::move(y);
  if (!x_.empty()) grid_.build(x_, y_, d);
}

bool Refinement::NearPoints::within(double x, double y, double d) const {
  if (x_.empty()) return false;
  const double cell = grid_.cell_size();
  // The query's cell, clamped to the grid: a point beyond it by more than a cell is beyond d.
  const auto index = [&](double v, double v0, std::size_t n) {
    const double q = std::floor((v - v0) / cell);
    return static_cast<long>(std::clamp(q, -1.0, static_cast<double>(n)));
  };
  const long cx = index(x, grid_.x0(), grid_.nx()), cy = index(y, grid_.y0(), grid_.ny());
  const auto starts = grid_.cell_start();
  const auto order = grid_.order();
  for (long jy = std::max(cy - 1, 0L); jy <= std::min(cy + 1, static_cast<long>(grid_.ny()) - 1); ++jy)
    for (long jx = std::max(cx - 1, 0L); jx <= std::min(cx + 1, static_cast<long>(grid_.nx()) - 1); ++jx) {
      const std::size_t c = static_cast<std::size_t>(jy) * grid_.nx() + static_cast<std::size_t>(jx);
      for (std::uint32_t k = starts[c]; k < starts[c + 1]; ++k) {
        const std::uint32_t p = order[k];
        const double dx = x_[p] - x, dy = y_[p] - y;
        if (dx * dx + dy * dy < d * d) return true;
      }
    }
  return false;
}

namespace {

// A point's distance to a region: 0 inside it; to a rectangle's box or a polygon's edges outside.
double distance_to(const Shape& region, Point p) {
  if (contains(region, p)) return 0.0;
  if (const auto* r = std::get_if<Rectangle>(&region))
    return std::hypot(std::max({r->x0 - p.x, 0.0, p.x - r->x1}), std::max({r->y0 - p.y, 0.0, p.y - r->y1}));
  const auto& v = std::get<Polygon>(region).vertices;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Point a = v[k], b = v[(k + 1) % v.size()];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double along = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    nearest = std::min(nearest, std::hypot(p.x - a.x - along * ex, p.y - a.y - along * ey));
  }
  return nearest;
}

}  // namespace

void Refinement::find_sources(const ParticleStore& s, const NeighbourList& list) {
  const double reach = std::max(options_.near_surface, options_.near_walls) * (1.0 + options_.hysteresis);
  if (options_.near_walls > 0.0) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] != ParticleKind::fluid) x.push_back(s.x[i]), y.push_back(s.y[i]);
    boundary_.build(std::move(x), std::move(y), reach);
  }
  if (options_.near_surface <= 0.0) return;
  // The surface: fluid whose kernel is not full of fluid and walls.
  constexpr double surface_kernel_sum = 0.85;
  surface_flag_.assign(s.size(), 0);
  std::visit(
      [&](const auto& kernel) {
        parallel_for_particles(s.size(), [&](std::size_t i) {
          if (s.kind[i] != ParticleKind::fluid) return;
          double sum = s.m[i] / s.rho[i] * kernel.W(0.0, s.h[i]);
          for (const std::uint32_t j : list.of(i)) {
            double dx, dy;
            separation(s, i, j, dx, dy);
            sum += s.m[j] / s.rho[j] * kernel.W(std::sqrt(dx * dx + dy * dy), 0.5 * (s.h[i] + s.h[j]));
          }
          surface_flag_[i] = sum < surface_kernel_sum;
        });
      },
      kernel_);
  std::vector<double> x, y;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (surface_flag_[i]) x.push_back(s.x[i]), y.push_back(s.y[i]);
  surface_.build(std::move(x), std::move(y), reach);
}

bool Refinement::wants_refinement(const ParticleStore& s, const NeighbourList& list, std::size_t i, double relax) const {
  const double x = s.x[i], y = s.y[i];
  if (in_zone(x, y)) return true;
  if (options_.near_surface > 0.0 && surface_.within(x, y, relax * options_.near_surface)) return true;
  if (options_.near_walls > 0.0 && boundary_.within(x, y, relax * options_.near_walls)) return true;
  for (const NearRegion& r : options_.near)
    if (distance_to(r.region, {x, y}) < relax * r.distance) return true;
  return (options_.min_neighbours > 0 && list.of(i).size() < static_cast<std::size_t>(options_.min_neighbours)) ||
         (options_.velocity_gradient > 0.0 && velocity_gradient(s, list, i) > options_.velocity_gradient / relax);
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

void Refinement::grade_smoothing_length(ParticleStore& s, const NeighbourList& list, int sweeps) {
  if (options_.transition <= 0.0) return;
  std::vector<double>& h = options_.grades_reference ? s.h0 : s.h;
  const double alpha = options_.alpha, lambda = (1.0 - alpha) * options_.h_over_dp / options_.transition;
  graded_.resize(s.size());
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    parallel_for_particles(s.size(), [&](std::size_t i) {
      if (s.kind[i] != ParticleKind::fluid) {
        graded_[i] = h[i];
        return;
      }
      double hi = options_.unsplit_h * std::pow(alpha, s.level[i]);
      for (const std::uint32_t j : list.of(i)) {
        double dx, dy;
        separation(s, i, j, dx, dy);
        hi = std::max(hi, h[j] - lambda * std::sqrt(dx * dx + dy * dy));
      }
      graded_[i] = hi;
    });
    h.swap(graded_);
  }
}

void Refinement::persist(io::Archive& archive) {
  archive.section("refinement");
  archive.value(parent_of_);
}

std::size_t Refinement::split(ParticleStore& s, const NeighbourList& list) {
  OwnParticles every;
  return split(s, list, every);
}

std::size_t Refinement::merge(ParticleStore& s, const NeighbourList& list) {
  OwnParticles every;
  return merge(s, list, every);
}

double Refinement::reach(double h) const {
  const double distance = std::max(options_.near_surface, options_.near_walls) * (1.0 + options_.hysteresis);
  const double siblings = 2.0 * options_.unsplit_h / options_.h_over_dp;
  return distance + 2.0 * support_ * h + siblings;
}

std::size_t Refinement::split(ParticleStore& s, const NeighbourList& list, OwnParticles& own) {
  const std::size_t n = s.size(), mine = own.of(n);
  own_daughters_ = daughters_ = 0;
  refine_.assign(n, 0);
  keep_.assign(n, 0);
  split_.assign(n, 0);
  find_sources(s, list);
  const double relaxed = 1.0 + options_.hysteresis;
  parallel_for_particles(n, [&](std::size_t i) {
    if (s.kind[i] != ParticleKind::fluid) return;
    keep_[i] = wants_refinement(s, list, i, relaxed);
    if (!keep_[i] || !wants_refinement(s, list, i, 1.0)) return;
    refine_[i] = 1;
    split_[i] = i < mine && s.level[i] < options_.max_level && daughters_fit(s, list, i);
  });
  // The owners' choice over every process, by id; a halo's copy splits as its owner chose.
  std::vector<std::uint64_t> chosen;
  for (std::size_t i = 0; i < mine; ++i)
    if (split_[i]) chosen.push_back(s.id[i]);
  const std::size_t own_count = chosen.size();
  std::vector<std::uint64_t> every = own.every(chosen);
  if (every.empty()) return 0;
  std::sort(every.begin(), every.end());
  for (std::size_t i = mine; i < n; ++i) split_[i] = std::binary_search(every.begin(), every.end(), s.id[i]);
  const std::size_t count = rank_flagged(split_);  // the own parents first: they come first

  // Daughters 1-3 are whole copies of the parent, appended in the parents' order.
  copies_.resize(3 * count);
  for (std::size_t r = 0; r < count; ++r) std::fill_n(copies_.begin() + 3 * r, 3, parents_[r]);
  const std::size_t first_copy = s.append_copies(copies_);
  own_daughters_ = 3 * own_count;
  daughters_ = 3 * count;
  const std::uint64_t first_id = s.take_ids(4 * every.size(), 4);  // siblings share id / 4
  if (options_.merge)
    for (std::size_t g = 0; g < every.size(); ++g) parent_of_[first_id / 4 + g] = every[g];
  const bool has_h0 = s.enabled(OptionalField::reference_smoothing_length);
  const bool has_h_half = s.enabled(OptionalField::staggered_smoothing_length);
  const double alpha = options_.alpha;
  parallel_for_particles(count, [&](std::size_t r) {
    const std::size_t parent = parents_[r];
    const auto g = static_cast<std::uint64_t>(std::lower_bound(every.begin(), every.end(), s.id[parent]) - every.begin());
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
      s.id[d] = first_id + 4 * g + k;
    }
  });
  return own_count;
}

void Refinement::place_daughters(ParticleStore& s, OwnParticles& own) {
  if (own_daughters_ == 0 || own.count == OwnParticles{}.count) return;  // none, or no halo to go before
  move_particles(s, s.size() - daughters_, own_daughters_, own.count);
  own.count += own_daughters_;
  own_daughters_ = daughters_ = 0;
}

Refinement::Group Refinement::centre_of(const ParticleStore& s, const std::array<std::size_t, 4>& k4) const {
  Group g{0.0, 0.0, 0.0, 0.0};
  for (const std::size_t k : k4) {
    double dx, dy;  // relative to the first, across periodic axes
    separation(s, k, k4[0], dx, dy);
    g.mass += s.m[k];
    g.volume += s.m[k] / s.rho[k];
    g.cx += s.m[k] * dx;
    g.cy += s.m[k] * dy;
  }
  g.cx /= g.mass;
  g.cy /= g.mass;
  return g;
}

std::size_t Refinement::merge(ParticleStore& s, const NeighbourList& list, OwnParticles& own) {
  if (!options_.merge) return 0;
  const std::size_t listed = list.size(), n = s.size(), mine = own.of(n);
  // Candidates: fluid particles of the list, finer than level 0, not split this step, that no
  // criterion wants finer and that are away from every zone (a margin of two parent spacings, so
  // that a merged particle does not split again at once).
  siblings_.clear();
  for (std::size_t i = 0; i < std::min(listed, refine_.size()); ++i) {
    if (keep_[i] || split_[i] || s.kind[i] != ParticleKind::fluid || s.level[i] == 0) continue;
    if (near_zone(s.x[i], s.y[i], 4.0 * particle_spacing(s.m[i], rho0_))) continue;
    siblings_.emplace_back(s.id[i], static_cast<std::uint32_t>(i));
  }
  std::sort(siblings_.begin(), siblings_.end());
  // A group is the four daughters of one split, all candidates, still within their parent's
  // spacing of their centre; it is chosen where its first daughter is owned.
  std::vector<std::uint64_t> chosen;
  for (std::size_t first = 0; first + 3 < siblings_.size(); ++first) {
    const std::uint64_t group = siblings_[first].first / 4;
    if (siblings_[first].first != 4 * group || siblings_[first].second >= mine || siblings_[first + 3].first != 4 * group + 3 ||
        !parent_of_.contains(group))
      continue;
    std::array<std::size_t, 4> k4;
    for (std::size_t k = 0; k < 4; ++k) k4[k] = siblings_[first + k].second;
    const std::size_t i = k4[0];
    const Group g = centre_of(s, k4);
    const double reach = 2.0 * particle_spacing(s.m[i], rho0_);
    const bool together = std::all_of(k4.begin(), k4.end(), [&](std::size_t k) {
      double dx, dy;
      separation(s, k, i, dx, dy);
      return (dx - g.cx) * (dx - g.cx) + (dy - g.cy) * (dy - g.cy) < reach * reach;
    });
    if (together) chosen.push_back(group);
  }
  const std::size_t own_groups = chosen.size();
  const std::vector<std::uint64_t> every = own.every(chosen);
  if (every.empty()) return 0;
  // Every daughter here, by id, to find each chosen group's members (a halo's copies among them).
  siblings_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (s.kind[i] == ParticleKind::fluid && s.level[i] > 0) siblings_.emplace_back(s.id[i], static_cast<std::uint32_t>(i));
  std::sort(siblings_.begin(), siblings_.end());
  removed_.assign(n, 0);
  for (const std::uint64_t group : every) {
    const auto parent = parent_of_.find(group);
    if (parent == parent_of_.end()) throw std::logic_error("Refinement::merge: a group chosen with no parent");
    const std::uint64_t parent_id = parent->second;
    parent_of_.erase(parent);
    auto at = std::lower_bound(siblings_.begin(), siblings_.end(), std::pair<std::uint64_t, std::uint32_t>{4 * group, 0});
    std::array<std::size_t, 4> k4;
    std::size_t found = 0;
    for (; at != siblings_.end() && at->first / 4 == group; ++at) k4[found++] = at->second;
    if (found < 4) {  // the halo's edge holds part of the group: its copies go (its owners merge it)
      for (std::size_t k = 0; k < found; ++k) {
        if (k4[k] < mine) throw std::logic_error("Refinement::merge: an own particle of a group whose siblings are out of reach");
        removed_[k4[k]] = 1;
      }
      continue;
    }
    const std::size_t i = k4[0];  // the first daughter keeps the merged particle
    const Group g = centre_of(s, k4);
    s.for_each_field([&](std::string_view name, auto& values) {
      using T = typename std::remove_reference_t<decltype(values)>::value_type;
      if constexpr (std::is_same_v<T, double>) {
        if (name == "x" || name == "y" || name == "m") return;
        double mean = 0.0;
        for (const std::size_t k : k4) mean += s.m[k] * values[k];
        values[i] = mean / g.mass;
      }
    });
    s.x[i] += g.cx;
    s.y[i] += g.cy;
    s.m[i] = g.mass;
    s.rho[i] = g.mass / g.volume;
    s.h[i] /= options_.alpha;
    if (s.enabled(OptionalField::reference_smoothing_length)) s.h0[i] /= options_.alpha;
    if (s.enabled(OptionalField::staggered_smoothing_length)) s.h_half[i] /= options_.alpha;
    s.level[i] = static_cast<std::uint8_t>(s.level[i] - 1);
    if (options_.transition > 0.0) {  // the band raised the daughters' h: the parent takes its level's, and the band its place
      std::vector<double>& graded = options_.grades_reference ? s.h0 : s.h;
      graded[i] = options_.unsplit_h * std::pow(options_.alpha, s.level[i]);
    }
    s.id[i] = parent_id;
    for (std::size_t k = 1; k < 4; ++k) removed_[k4[k]] = 1;
  }
  std::size_t own_removed = 0;
  for (std::size_t i = 0; i < mine; ++i) own_removed += removed_[i];
  s.remove_if_flagged(removed_);
  if (own.count != OwnParticles{}.count) own.count -= own_removed;
  return own_groups;
}

}  // namespace sph
