#pragma once
// Particle shifting: each step, fluid particles move a little down the gradient of the particle
// concentration, which keeps the lattice from clumping and tearing (Lind et al. 2012):
//   delta r_i = -D_i grad C_i,   grad C_i = sum_j V_j [1 + R f_ij^n] grad_i W_ij,
// with Lind's tensile term R f_ij^n (f_ij of (20); R = 0.2, n = 4) and Skillen et al.'s (2013)
// D_i = A h_i |v_i| dt (A = 2 as DualSPHysics): a particle at rest is not shifted.
// At a free surface grad C points into the fluid, and shifting down it would spread the surface
// outwards. The renormalisation matrix B_i = sum_j V_j x_ji (x) grad_i W_ij (the identity where the
// kernel is full; symmetric here, since grad W is parallel to x_ij) tells where the surface is
// (Marrone et al. 2010): with lambda_i its smallest eigenvalue,
//   lambda_i >= 0.75          interior: the whole shift
//   0.2 <= lambda_i < 0.75    near the surface: only the part along it, delta r - (delta r . n) n,
//                             n the renormalised normal -B_i^{-1} sum_j V_j grad_i W_ij, normalised
//                             (the tangential treatment of Lind 2012 and of delta+-SPH, Sun 2017)
//   lambda_i < 0.2            a splash, no neighbourhood to even out: not shifted.
// |delta r_i| is capped at max_shift dp_i. The density and the velocity move with the particle, by
// a first-order Taylor expansion with the renormalised gradients (Lind et al. 2012):
//   rho_i += delta r_i . grad rho_i,  v_i += (grad v)_i delta r_i,   grad phi_i = B_i^{-1} sum_j V_j (phi_j - phi_i) grad_i W_ij
// (without it a particle shifted through a hydrostatic pressure gradient would carry the density of
// where it came from). Wall particles complete the kernel near walls and are never shifted.

#include <Eigen/Dense>
#include <cmath>
#include <span>
#include <vector>

#include "sph/particles/particle_store.hpp"
#include "sph/physics/pair_traversal.hpp"
#include "sph/physics/terms/term.hpp"

namespace sph {

struct ShiftingOptions {
  double A = 2.0;          // D = A h |v| dt
  double R = 0.2;          // the tensile term's weight (0: none)
  int n = 4;               // and its exponent
  double max_shift = 0.1;  // the largest shift in one step, in units of the particle's spacing
};

class ParticleShifting {
 public:
  virtual ~ParticleShifting() = default;
  // Computes this step's shift from the current pairs into shift_x, shift_y and moves the fluid:
  // the particles with a list (NeighbourList::listed), over dt, or over steps[i] when given (local
  // time stepping).
  virtual void apply(ParticleStore& store, const NeighbourList& neighbours, double dt, std::span<const double> steps = {}) = 0;
  virtual PairColumns columns() const = 0;
};

template <bool kTensile>
class LindShifting final : public ParticleShifting {
 public:
  static constexpr double interior_lambda = 0.75, splash_lambda = 0.2;

  LindShifting(const PairGeometry& pairs, ShiftingOptions options, double rho0)
      : pairs_(pairs), o_(options), rho0_(rho0) {}
  static constexpr PairColumns kColumns{.kernel_ratio = kTensile};
  PairColumns columns() const override { return kColumns; }

  void apply(ParticleStore& s, const NeighbourList& list, double dt, std::span<const double> steps = {}) override {
    const std::size_t n = s.size();
    volume_.resize(n);
    correction_.resize(n);
    parallel_for_particles(n, [&](std::size_t i) { volume_[i] = s.m[i] / s.rho[i]; });
    parallel_for_pairs(n, list, [&](std::size_t i) {
      const Shift shift = s.kind[i] == ParticleKind::fluid ? displacement(s, list, i, steps.empty() ? dt : steps[i]) : Shift{};
      s.shift_x[i] = shift.dr.x();
      s.shift_y[i] = shift.dr.y();
      correction_[i] = shift.change;
    });
    parallel_for_particles(n, [&](std::size_t i) {
      if (!list.has_list(i)) return;
      s.x[i] += s.shift_x[i];
      s.y[i] += s.shift_y[i];
      s.rho[i] += correction_[i].x();
      s.vx[i] += correction_[i].y();
      s.vy[i] += correction_[i].z();
    });
  }

 private:
  struct Shift {
    Eigen::Vector2d dr = Eigen::Vector2d::Zero();
    Eigen::Vector3d change = Eigen::Vector3d::Zero();  // of rho, vx, vy
  };

  Shift displacement(const ParticleStore& s, const NeighbourList& list, std::size_t i, double dt) const {
    Eigen::Matrix2d B = Eigen::Matrix2d::Zero();
    Eigen::Matrix<double, 2, 3> differences = Eigen::Matrix<double, 2, 3>::Zero();  // sum V_j (phi_j - phi_i) grad W
    Eigen::Vector2d grad_c = Eigen::Vector2d::Zero(), grad_c_tensile = Eigen::Vector2d::Zero();
    const Eigen::Vector3d phi_i(s.rho[i], s.vx[i], s.vy[i]);
    for_each_pair(pairs_, list, i, kColumns, [&](const Pair& p) {
      const Eigen::Vector2d x(p.dx, p.dy);
      const Eigen::Vector2d v_grad_w = (volume_[p.j] * p.F) * x;  // V_j grad_i W_ij
      B -= v_grad_w * x.transpose();                               // x_ji (x) grad W = -F x_ij x_ij^T
      grad_c += v_grad_w;
      if constexpr (kTensile) grad_c_tensile += (1.0 + o_.R * integer_power(p.kernel_ratio, o_.n)) * v_grad_w;
      differences += v_grad_w * (Eigen::Vector3d(s.rho[p.j], s.vx[p.j], s.vy[p.j]) - phi_i).transpose();
    });
    if constexpr (!kTensile) grad_c_tensile = grad_c;
    const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>().computeDirect(B, Eigen::EigenvaluesOnly).eigenvalues()(0);
    if (!(lambda >= splash_lambda)) return {};
    const double speed = std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
    Shift shift;
    shift.dr = -o_.A * s.h[i] * speed * dt * grad_c_tensile;
    const Eigen::Matrix2d L = B.inverse();
    if (lambda < interior_lambda) {
      const Eigen::Vector2d normal = -(L * grad_c);
      if (normal.norm() > 0.0) {
        const Eigen::Vector2d n = normal.normalized();
        shift.dr -= shift.dr.dot(n) * n;
      }
    }
    const double cap = o_.max_shift * particle_spacing(s.m[i], rho0_), length = shift.dr.norm();
    if (length > cap) shift.dr *= cap / length;
    shift.change = (L * differences).transpose() * shift.dr;  // (grad phi)^T delta r
    return shift;
  }

  const PairGeometry& pairs_;
  ShiftingOptions o_;
  double rho0_;
  std::vector<double> volume_;
  std::vector<Eigen::Vector3d> correction_;
};

}  // namespace sph
