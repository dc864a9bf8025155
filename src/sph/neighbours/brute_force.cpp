#include "sph/neighbours/brute_force.hpp"

#include <numeric>

namespace sph {

void BruteForceSearch::build(const SearchInput& in, NeighbourList& out) {
  validate_search_input(in);
  const std::size_t n = in.x.size();
  identity_.resize(n);
  std::iota(identity_.begin(), identity_.end(), 0u);
  csr_.build(
      identity_,
      [&](std::uint32_t i, std::vector<std::uint32_t>& found) {
        for (std::uint32_t j = 0; j < n; ++j)
          if (j != i && within_support(in.x[i] - in.x[j], in.y[i] - in.y[j], in.h[i], in.h[j], in.support))
            found.push_back(j);
      },
      out);
}

}  // namespace sph
