#include "sph/boundary/open_boundaries.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sph/io/archive.hpp"
#include "sph/particles/parallel.hpp"
#include "sph/particles/particle_transfer.hpp"

namespace sph {

std::string_view to_string(OpeningKind kind) { return kind == OpeningKind::inlet ? "inlet" : "outlet"; }

FlowDirection parse_flow_direction(std::string_view text) {
  if (text == "+x") return {0, 1};
  if (text == "-x") return {0, -1};
  if (text == "+y") return {1, 1};
  if (text == "-y") return {1, -1};
  throw std::invalid_argument("unknown flow direction '" + std::string(text) + "' (choose +x, -x, +y or -y)");
}

namespace {

// An opening's zone in its own frame: `along` the flow (growing in the flow's direction) and
// `across` it. An inlet's inner face is at `end`, an outlet's at `start`.
struct ZoneFrame {
  FlowDirection flow;
  double start, end;    // the zone along the flow
  double across0, across1;

  explicit ZoneFrame(const OpeningOptions& o) : flow(o.flow) {
    const Rectangle& r = o.region;
    const double a0 = flow.axis == 0 ? r.x0 : r.y0, a1 = flow.axis == 0 ? r.x1 : r.y1;
    start = flow.sign > 0 ? a0 : -a1;
    end = flow.sign > 0 ? a1 : -a0;
    across0 = flow.axis == 0 ? r.y0 : r.x0;
    across1 = flow.axis == 0 ? r.y1 : r.x1;
  }
  double along(double x, double y) const { return flow.sign * (flow.axis == 0 ? x : y); }
  bool in_span(double x, double y) const {
    const double c = flow.axis == 0 ? y : x;
    return c >= across0 && c < across1;
  }
  double depth() const { return end - start; }
  // Moves a point by `distance` along the flow.
  void shift(double& x, double& y, double distance) const { (flow.axis == 0 ? x : y) += flow.sign * distance; }
};

}  // namespace

OpenBoundaries::OpenBoundaries(std::vector<OpeningOptions> openings, Kernel kernel, TaitEquationOfState eos)
    : openings_(std::move(openings)), kernel_(kernel), eos_(eos), flows_(openings_.size()) {}

double OpenBoundaries::mass_in() const {
  long double sum = 0.0;
  for (const OpeningFlow& f : flows_) sum += f.mass_in;
  return static_cast<double>(sum);
}

double OpenBoundaries::mass_out() const {
  long double sum = 0.0;
  for (const OpeningFlow& f : flows_) sum += f.mass_out;
  return static_cast<double>(sum);
}

int OpenBoundaries::opening_of(double x, double y) const {
  for (std::size_t k = 0; k < openings_.size(); ++k) {
    const ZoneFrame z(openings_[k]);
    const double a = z.along(x, y), margin = 0.5 * z.depth();
    if (z.in_span(x, y) && a >= z.start - margin && a < z.end + margin) return static_cast<int>(k);
  }
  return -1;
}

int OpenBoundaries::zone_holding(double x, double y) const {
  for (std::size_t k = 0; k < openings_.size(); ++k) {
    const ZoneFrame z(openings_[k]);
    const double a = z.along(x, y);
    if (z.in_span(x, y) && a >= z.start && a < z.end) return static_cast<int>(k);
  }
  return -1;
}

void OpenBoundaries::move(ParticleStore& s, double t0, double t1) {
  if (openings_.empty()) return;
  const double dt = t1 - t0;
  parallel_for_particles(s.size(), [&](std::size_t i) {
    if (s.kind[i] != ParticleKind::buffer) return;
    s.x[i] += dt * s.vx[i];
    s.y[i] += dt * s.vy[i];
  });
  set_state(s, t1);
}

void OpenBoundaries::set_state(ParticleStore& s, double t) {
  if (s.empty()) return;  // everything has left: nothing to set, and no h to size the grid by
  const bool extrapolates =
      std::any_of(openings_.begin(), openings_.end(), [](const OpeningOptions& o) { return !o.velocity || !o.pressure; });
  const double support = kernel_support(kernel_);
  if (extrapolates) {
    const double h_max = *std::max_element(s.h.begin(), s.h.end());
    grid_.build(s.x, s.y, support * h_max);
  }
  const auto order = grid_.order();
  const auto cell_start = grid_.cell_start();
  std::visit(
      [&](const auto& kernel) {
        parallel_for_particles(s.size(), [&](std::size_t b) {
          if (s.kind[b] != ParticleKind::buffer) return;
          const int k = opening_of(s.x[b], s.y[b]);
          if (k < 0) return;  // past its zone: removed at the step's end
          const OpeningOptions& o = openings_[static_cast<std::size_t>(k)];
          if (o.velocity) {
            const auto [vx, vy] = o.velocity(s.x[b], s.y[b], t);
            s.vx[b] = vx;
            s.vy[b] = vy;
          }
          if (o.pressure) s.rho[b] = eos_.density(o.pressure(s.x[b], s.y[b], t) + eos_.background);
          if (o.velocity && o.pressure) return;
          // The mirror point across the inner face, and the fluid around it.
          const ZoneFrame z(o);
          const double face = o.kind == OpeningKind::inlet ? z.end : z.start;
          double gx = s.x[b], gy = s.y[b];
          z.shift(gx, gy, 2.0 * (face - z.along(s.x[b], s.y[b])));
          const double h = s.h[b], reach = support * h;
          const InverseSmoothingLength inverse{1.0 / h};
          Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
          Eigen::Matrix3d rhs = Eigen::Matrix3d::Zero();  // columns: rho, vx, vy
          const double size = grid_.cell_size();
          const auto cell = [&](double v, double v0, std::size_t n) {
            return static_cast<long>(std::clamp(std::floor((v - v0) / size), 0.0, static_cast<double>(n - 1)));
          };
          const long cx = cell(gx, grid_.x0(), grid_.nx()), cy = cell(gy, grid_.y0(), grid_.ny());
          for (long j_y = std::max(0L, cy - 1); j_y <= std::min<long>(static_cast<long>(grid_.ny()) - 1, cy + 1); ++j_y)
            for (long j_x = std::max(0L, cx - 1); j_x <= std::min<long>(static_cast<long>(grid_.nx()) - 1, cx + 1); ++j_x) {
              const std::size_t c = static_cast<std::size_t>(j_y) * grid_.nx() + static_cast<std::size_t>(j_x);
              for (std::uint32_t n = cell_start[c]; n < cell_start[c + 1]; ++n) {
                const std::uint32_t j = order[n];
                if (s.kind[j] != ParticleKind::fluid) continue;
                const double dx = s.x[j] - gx, dy = s.y[j] - gy, r = std::hypot(dx, dy);
                if (r >= reach) continue;
                const double V = s.m[j] / s.rho[j], W = kernel.W(r, inverse), F = kernel.grad_factor(r, inverse);
                // The gradient at g of W(|x_g - x_j|): F (x_g - x_j).
                const Eigen::Vector3d w(W, -F * dx, -F * dy), d(1.0, dx, dy);
                A.noalias() += V * w * d.transpose();
                rhs.noalias() += V * w * Eigen::RowVector3d(s.rho[j], s.vx[j], s.vy[j]);
              }
            }
          if (!(A(0, 0) > 0.0)) return;  // no fluid in reach: the buffer keeps its state
          Eigen::Vector3d value;
          const Eigen::Vector2d offset(s.x[b] - gx, s.y[b] - gy);
          if (std::abs(A.determinant()) >= 1e-3) {
            const Eigen::Matrix3d solved = A.partialPivLu().solve(rhs);  // rows: value, d/dx, d/dy
            value = solved.row(0).transpose() + solved.bottomRows<2>().transpose() * offset;
          } else {
            value = rhs.row(0).transpose() / A(0, 0);  // Shepard
          }
          if (!o.pressure) s.rho[b] = value(0);
          if (!o.velocity) {
            s.vx[b] = value(1);
            s.vy[b] = value(2);
          }
        });
      },
      kernel_);
}

bool OpenBoundaries::exchange(ParticleStore& s, OwnParticles& own) {
  if (openings_.empty()) return false;
  const std::size_t n = own.of(s.size());  // another process's copies are its to change
  remove_flag_.assign(s.size(), 0);
  copies_.clear();
  copy_openings_.clear();
  bool changed = false;
  const bool staggered = s.enabled(OptionalField::staggered);
  const auto become_fluid = [&](std::size_t i) {
    s.kind[i] = ParticleKind::fluid;
    if (staggered) {  // leapfrog's half-step state starts at the buffer's own
      s.vx_half[i] = s.vx[i];
      s.vy_half[i] = s.vy[i];
      s.rho_half[i] = s.rho[i];
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] != ParticleKind::fluid && s.kind[i] != ParticleKind::buffer) continue;
    const bool buffer = s.kind[i] == ParticleKind::buffer;
    // The opening whose zone holds the particle: a buffer particle up to half a zone past it
    // (it moves less than that in a step), a fluid particle inside it.
    const int owner = buffer ? opening_of(s.x[i], s.y[i]) : zone_holding(s.x[i], s.y[i]);
    if (owner < 0) continue;
    const std::size_t k = static_cast<std::size_t>(owner);
    const ZoneFrame z(openings_[k]);
    const double a = z.along(s.x[i], s.y[i]);
    OpeningFlow& flow = flows_[k];
    if (openings_[k].kind == OpeningKind::inlet) {
      if (buffer && a >= z.end) {  // into the fluid; its copy refills the zone one depth behind
        become_fluid(i);
        copies_.push_back(static_cast<std::uint32_t>(i));
        copy_openings_.push_back(k);
        flow.mass_in += s.m[i];
        ++flow.particles_in;
      } else if (!buffer || a < z.start) {  // fluid back in the zone, or buffer out of its far side
        remove_flag_[i] = 1;
        flow.mass_out += s.m[i];
        ++flow.particles_out;
      }
    } else if (!buffer) {  // the fluid leaves
      s.kind[i] = ParticleKind::buffer;
      flow.mass_out += s.m[i];
      ++flow.particles_out;
      changed = true;
    } else if (a >= z.end) {
      remove_flag_[i] = 1;
    } else if (a < z.start) {  // flowed back into the fluid
      become_fluid(i);
      flow.mass_in += s.m[i];
      ++flow.particles_in;
      changed = true;
    }
  }
  // Every process takes the same ids; each refill the one of its source's rank among them all.
  std::vector<std::uint64_t> sources(copies_.size());
  for (std::size_t c = 0; c < copies_.size(); ++c) sources[c] = s.id[copies_[c]];
  std::vector<std::uint64_t> every = own.every(sources);
  if (!every.empty()) {
    std::sort(every.begin(), every.end());
    const std::uint64_t first_id = s.take_ids(every.size());
    const std::size_t first = s.append_copies(copies_);
    for (std::size_t c = 0; c < copies_.size(); ++c) {
      const std::size_t i = first + c;
      const ZoneFrame z(openings_[copy_openings_[c]]);
      s.kind[i] = ParticleKind::buffer;
      s.id[i] = first_id + static_cast<std::uint64_t>(std::lower_bound(every.begin(), every.end(), sources[c]) - every.begin());
      z.shift(s.x[i], s.y[i], -z.depth());
    }
    remove_flag_.resize(s.size(), 0);
    if (first > n && !copies_.empty()) {  // a halo follows the own particles: the refills go before it
      move_particles(s, first, copies_.size(), n);
      std::rotate(remove_flag_.begin() + static_cast<std::ptrdiff_t>(n), remove_flag_.begin() + static_cast<std::ptrdiff_t>(first),
                  remove_flag_.end());
    }
    if (own.count != OwnParticles{}.count) own.count += copies_.size();
    changed = changed || !copies_.empty();
  }
  if (std::find(remove_flag_.begin(), remove_flag_.end(), 1) != remove_flag_.end()) {
    const std::size_t removed = s.remove_if_flagged(remove_flag_);
    if (own.count != OwnParticles{}.count) own.count -= removed;  // only own particles are flagged
    changed = true;
  }
  return changed;
}

double OpenBoundaries::reach(double h) const {
  double deepest = 0.0;
  for (const OpeningOptions& o : openings_)
    if (!o.velocity || !o.pressure) deepest = std::max(deepest, ZoneFrame(o).depth());
  return deepest > 0.0 ? 3.0 * deepest + kernel_support(kernel_) * h : 0.0;
}

void OpenBoundaries::persist(io::Archive& archive, const std::vector<OpeningFlow>* flows) {
  archive.section("openings");
  std::vector<OpeningFlow> saved = flows && !archive.loading() ? *flows : std::vector<OpeningFlow>{};
  for (OpeningFlow& f : flows && !archive.loading() ? saved : flows_) {
    archive(f.mass_in, f.mass_out, f.particles_in, f.particles_out);
    if (archive.loading() && !(std::isfinite(f.mass_in) && std::isfinite(f.mass_out) && f.mass_in >= 0 && f.mass_out >= 0))
      archive.refuse("an opening's flow of " + std::to_string(static_cast<double>(f.mass_in)) + " kg/m in and " +
                     std::to_string(static_cast<double>(f.mass_out)) + " kg/m out");
  }
}

}  // namespace sph
