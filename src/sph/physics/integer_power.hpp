#pragma once

namespace sph {

// x^n for a small whole n (the exponents of (20) - (22), Tait's gamma): a few multiplications
// where std::pow costs about fifty cycles.
inline double integer_power(double x, int n) {
  double p = 1.0;
  for (int k = 0; k < n; ++k) p *= x;
  return p;
}

}  // namespace sph
