// Counts every heap allocation of the test program it is linked into (it replaces the global
// operator new), to check that a hot loop makes none once its buffers have grown.
#pragma once

#include <cstddef>

namespace sph::test_support {
std::size_t heap_allocations();
}  // namespace sph::test_support
