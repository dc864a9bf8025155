#pragma once
// The reference backend: every pair is tested. O(N^2); the other backends are tested against it.

#include <vector>

#include "sph/neighbours/csr_builder.hpp"
#include "sph/neighbours/neighbour_search.hpp"

namespace sph {

class BruteForceSearch final : public NeighbourSearch {
 public:
  std::string_view name() const override { return "brute_force"; }
  void build(const SearchInput& in, NeighbourList& out) override;

 private:
  std::vector<std::uint32_t> identity_;
  CsrBuilder csr_;
};

}  // namespace sph
