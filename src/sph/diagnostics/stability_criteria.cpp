#include "sph/diagnostics/stability_criteria.hpp"

#include <cstdio>

namespace sph {

std::string StabilityVerdict::describe() const {
  char text[256];
  if (where.known())
    std::snprintf(text, sizeof text, "%s %.4g > %.4g at t = %.4g s (particle %llu at (%.4g, %.4g))", measure.c_str(), value,
                  limit, t, static_cast<unsigned long long>(where.id), where.x, where.y);
  else
    std::snprintf(text, sizeof text, "%s %.4g > %.4g at t = %.4g s", measure.c_str(), value, limit, t);
  return text;
}

std::optional<StabilityVerdict> judge_stability(const StabilityCriteria& c, const FlowDiagnostics& f,
                                                std::optional<double> energy_gain, double t) {
  auto broken = [&](const char* measure, double value, double limit, ParticleAt where) -> std::optional<StabilityVerdict> {
    if (!(value <= limit)) return StabilityVerdict{measure, value, limit, t, where};  // NaN breaks too
    return std::nullopt;
  };
  std::optional<StabilityVerdict> v;
  if ((v = broken("max_density_error", f.max_density_error, c.max_density_error, f.worst_density))) return v;
  if ((v = broken("wall_penetrations", static_cast<double>(f.wall_penetrations), static_cast<double>(c.max_wall_penetrations),
                  f.penetrating)))
    return v;
  if (energy_gain && (v = broken("energy_gain", *energy_gain, c.max_energy_gain, f.fastest))) return v;
  if ((v = broken("clumped_fraction", f.clumped_fraction, c.max_clumped_fraction, f.closest))) return v;
  if ((v = broken("void_fraction", f.void_fraction, c.max_void_fraction, f.at_void))) return v;
  if ((v = broken("kernel_sum_spread", f.kernel_sum_spread, c.max_kernel_sum_spread, f.kernel_sum_outlier))) return v;
  return broken("density_noise", f.density_noise, c.max_density_noise, f.density_outlier);
}

}  // namespace sph
