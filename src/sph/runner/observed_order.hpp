#pragma once
// The observed order of convergence: the slope p of log(error) against log(dp), fitted by least
// squares over the points with a finite positive error, so that error ~ C dp^p. None with fewer
// than two such points or a single dp. And its form for differences from the finest run, whose
// own error is unknown (generalised Richardson extrapolation).

#include <cmath>
#include <optional>
#include <vector>

namespace sph {

inline std::optional<double> observed_order(const std::vector<double>& dp, const std::vector<double>& error) {
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < dp.size() && k < error.size(); ++k) {
    if (!(std::isfinite(error[k]) && error[k] > 0.0 && dp[k] > 0.0)) continue;
    const double x = std::log(dp[k]), y = std::log(error[k]);
    n += 1.0, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double spread = n * sxx - sx * sx;
  if (n < 2.0 || spread <= 1e-12 * (1.0 + sxx)) return std::nullopt;
  return (n * sxy - sx * sy) / spread;
}

// Differences d_k of runs at dp_k from a finest run at dp_finest fitted as C (dp_k^p - dp_finest^p)
// (each run off the converged answer by C dp^p), by least squares in log d over p in [0.05, 8]
// (golden-section search; C in closed form for each p): the order p and the finest run's own
// error C dp_finest^p. With two differences the fit is exact; none with fewer, a dp not coarser
// than the finest, or a best p at the range's bound.
struct RichardsonFit {
  double order, finest_error;
};
inline std::optional<RichardsonFit> richardson_fit(const std::vector<double>& dp, const std::vector<double>& difference,
                                                   double dp_finest) {
  std::vector<std::pair<double, double>> points;
  for (std::size_t k = 0; k < dp.size() && k < difference.size(); ++k)
    if (std::isfinite(difference[k]) && difference[k] > 0.0 && dp[k] > dp_finest) points.emplace_back(dp[k], difference[k]);
  if (points.size() < 2 || !(dp_finest > 0.0)) return std::nullopt;
  // log C for an order p, and the fit's squared residual.
  const auto fit = [&](double p) {
    double log_c = 0.0;
    for (const auto& [h, d] : points) log_c += std::log(d) - std::log(std::pow(h, p) - std::pow(dp_finest, p));
    log_c /= static_cast<double>(points.size());
    double residual = 0.0;
    for (const auto& [h, d] : points) {
      const double r = std::log(d) - log_c - std::log(std::pow(h, p) - std::pow(dp_finest, p));
      residual += r * r;
    }
    return std::pair{log_c, residual};
  };
  double lo = 0.05, hi = 8.0;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 200 && hi - lo > 1e-10; ++k) {
    const double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
    if (fit(a).second <= fit(b).second) hi = b;
    else lo = a;
  }
  const double p = 0.5 * (lo + hi);
  if (p < 0.05 + 1e-6 || p > 8.0 - 1e-6) return std::nullopt;  // at a bound: the differences do not fall as a power
  return RichardsonFit{p, std::exp(fit(p).first) * std::pow(dp_finest, p)};
}

}  // namespace sph
