#include "sph/neighbours/brute_force.hpp"

namespace sph {

void BruteForceSearch::build(const SearchInput& in, NeighbourList& out) {
  validate_search_input(in);
  const std::size_t n = in.x.size();
  csr_.build(
      n, n,
      [&](std::size_t i, CsrBuilder::Writer& writer) {
        if (!in.lists(i)) return writer.close(static_cast<std::uint32_t>(i));
        std::uint32_t* found = writer.room(n);
        std::size_t count = 0;
        for (std::size_t j = 0; j < n; ++j) {
          found[count] = static_cast<std::uint32_t>(j);
          count += j != i && within_support(in.x[i] - in.x[j], in.y[i] - in.y[j], in.h[i], in.h[j], in.support);
        }
        writer.keep(count);
        writer.close(static_cast<std::uint32_t>(i));
      },
      out);
  out.listed.assign(in.listed.begin(), in.listed.end());
}

}  // namespace sph
