#pragma once
// Variable smoothing length, the paper's third group of methods. Each form sets the h of fluid
// particles; boundary particles are a fixed lattice and keep theirs. h0 is the particle's
// reference smoothing length (the scene's h, times alpha for each split).
//   (24) density:  h = h0 (rho0 / rho)^(1/d)
//   (25) mass:     h = K (m / rho)^(1/d)          (the paper: K = 2; scenes default to K = h0 / dp)
//   (26) rate:     dh/dt = -(h / (d rho)) drho/dt, integrated with the density (time/scheme.cpp)
//   (27) AKDE, adaptive kernel density estimation (Sigalotti et al. 2006):
//        pilot density rho^_i = sum_j m_j W(r_ij, h0_ij) over all neighbours (by the pilot search
//        with h0), log g = mean over the fluid of log rho^_i, lambda_i = k (rho^_i / g)^(-eps),
//        h_i = lambda_i h0_i. Recomputed at every evaluation, as PySPH's ADKE does.
// d = 2. h enters every pair through h_ij = (h_i + h_j) / 2 (pair_traversal.hpp).

#include <cmath>
#include <string_view>
#include <vector>

#include "sph/particles/particle_store.hpp"
#include "sph/neighbours/neighbour_search.hpp"
#include "sph/physics/pass.hpp"

namespace sph {

enum class SmoothingLengthForm { fixed, density, mass, rate, akde };
// "fixed", "density", "mass", "rate" or "akde"; throws std::invalid_argument otherwise.
SmoothingLengthForm parse_smoothing_length_form(std::string_view name);
std::string_view to_string(SmoothingLengthForm form);

struct SmoothingLengthOptions {
  SmoothingLengthForm form = SmoothingLengthForm::fixed;
  double K = 0.0;    // (25)
  double k = 1.0;    // AKDE's scale factor
  double eps = 0.5;  // AKDE's sensitivity, 0..1
};

// (24) and (25): h from the particle's density.
class DensitySmoothingLengthPass final : public Pass {
 public:
  DensitySmoothingLengthPass(SmoothingLengthForm form, double K, double rho0) : form_(form), K_(K), rho0_(rho0) {}
  std::string_view name() const override {
    return form_ == SmoothingLengthForm::density ? "smoothing_length_from_density" : "smoothing_length_from_mass";
  }
  bool reads_neighbours() const override { return false; }
  void run(ParticleStore& s, const NeighbourList&) override {
    parallel_for_particles(s.size(), [&](std::size_t i) {
      if (s.kind[i] != ParticleKind::fluid) return;
      s.h[i] = form_ == SmoothingLengthForm::density ? s.h0[i] * std::sqrt(rho0_ / s.rho[i]) : K_ * std::sqrt(s.m[i] / s.rho[i]);
    });
  }

 private:
  SmoothingLengthForm form_;
  double K_, rho0_;
};

// AKDE's pilot density, on the list the pilot search built with h0.
template <class Kernel, bool kPeriodic>
class AkdePilotDensityPass final : public Pass {
 public:
  AkdePilotDensityPass(Kernel kernel, Periodicity periodicity, std::vector<double>& pilot)
      : kernel_(kernel), periodicity_(periodicity), pilot_(pilot) {}
  std::string_view name() const override { return "akde_pilot_density"; }
  void run(ParticleStore& s, const NeighbourList& list) override {
    pilot_.resize(s.size());
    parallel_for_particles(s.size(), [&](std::size_t i) {
      if (s.kind[i] != ParticleKind::fluid) return;
      double rho = s.m[i] * kernel_.W(0.0, s.h0[i]);
      for (const std::uint32_t j : list.of(i)) {
        double dx = s.x[i] - s.x[j], dy = s.y[i] - s.y[j];
        if constexpr (kPeriodic) {
          if (periodicity_.lx > 0.0) dx = minimum_image(dx, periodicity_.lx);
          if (periodicity_.ly > 0.0) dy = minimum_image(dy, periodicity_.ly);
        }
        rho += s.m[j] * kernel_.W(std::sqrt(dx * dx + dy * dy), 0.5 * (s.h0[i] + s.h0[j]));
      }
      pilot_[i] = rho;
    });
  }

 private:
  Kernel kernel_;
  Periodicity periodicity_;
  std::vector<double>& pilot_;
};

// AKDE's new h from the pilot density.
class AkdeSmoothingLengthPass final : public Pass {
 public:
  AkdeSmoothingLengthPass(double k, double eps, const std::vector<double>& pilot, const OwnParticles& own)
      : k_(k), eps_(eps), pilot_(pilot), own_(own) {}
  std::string_view name() const override { return "akde_smoothing_length"; }
  bool reads_neighbours() const override { return false; }  // the pilot density (and its mean over all particles)
  void run(ParticleStore& s, const NeighbourList&) override {
    const std::size_t n = s.size();
    // The geometric mean of the fluid's, summed in index order: the same on any number of threads.
    double log_sum = 0.0, fluid = 0.0;
    for (std::size_t i = 0; i < own_.of(n); ++i)
      if (s.kind[i] == ParticleKind::fluid) {
        log_sum += std::log(pilot_[i]);
        fluid += 1.0;
      }
    log_sum = own_.total(log_sum);
    fluid = own_.total(fluid);
    if (fluid == 0.0) return;
    const double g = std::exp(log_sum / fluid);
    parallel_for_particles(n, [&](std::size_t i) {
      if (s.kind[i] == ParticleKind::fluid) s.h[i] = k_ * std::pow(pilot_[i] / g, -eps_) * s.h0[i];
    });
  }

 private:
  double k_, eps_;
  const std::vector<double>& pilot_;
  const OwnParticles& own_;
};

}  // namespace sph
