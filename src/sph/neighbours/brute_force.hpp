#pragma once
// The reference backend: every pair is tested. O(N^2); the other backends are tested against it.

#include "sph/neighbours/csr_builder.hpp"
#include "sph/neighbours/neighbour_search.hpp"

namespace sph {

class BruteForceSearch final : public NeighbourSearch {
 public:
  std::string_view name() const override { return "brute_force"; }
  void build(const SearchInput& in, NeighbourList& out) override;
  std::span<const std::uint32_t> search_order() const override { return {}; }

 private:
  CsrBuilder csr_;
};

}  // namespace sph
