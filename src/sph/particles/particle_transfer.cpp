#include "sph/particles/particle_transfer.hpp"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace sph {

namespace {

// A pack: the particle count, then each field's values for those particles, field after field.
using Count = std::uint64_t;

template <class T>
void append_bytes(std::vector<std::byte>& bytes, const T* values, std::size_t count) {
  const std::size_t at = bytes.size();
  bytes.resize(at + count * sizeof(T));
  if (count > 0) std::memcpy(bytes.data() + at, values, count * sizeof(T));
}

}  // namespace

void pack_particles(const ParticleStore& store, std::span<const std::uint32_t> which, std::vector<std::byte>& bytes) {
  const Count count = which.size();
  append_bytes(bytes, &count, 1);
  store.for_each_field([&](std::string_view, const auto& values) {
    using Value = typename std::remove_reference_t<decltype(values)>::value_type;
    static_assert(std::is_trivially_copyable_v<Value>);
    const std::size_t at = bytes.size();
    bytes.resize(at + which.size() * sizeof(Value));
    std::byte* out = bytes.data() + at;
    for (const std::uint32_t i : which) {
      std::memcpy(out, &values[i], sizeof(Value));
      out += sizeof(Value);
    }
  });
}

std::size_t append_packed(ParticleStore& store, std::span<const std::byte> bytes) {
  std::size_t appended = 0;
  while (!bytes.empty()) {
    Count count = 0;
    if (bytes.size() < sizeof(Count)) throw std::invalid_argument("append_packed: a pack cut short before its count");
    std::memcpy(&count, bytes.data(), sizeof(Count));
    bytes = bytes.subspan(sizeof(Count));
    const std::size_t n0 = store.size();
    store.for_each_field([&](std::string_view name, auto& values) {
      using Value = typename std::remove_reference_t<decltype(values)>::value_type;
      const std::size_t size = static_cast<std::size_t>(count) * sizeof(Value);
      if (bytes.size() < size) throw std::invalid_argument("append_packed: a pack cut short in its field '" + std::string(name) + "'");
      values.resize(n0 + count);
      if (count > 0) std::memcpy(values.data() + n0, bytes.data(), size);
      bytes = bytes.subspan(size);
    });
    appended += count;
  }
  return appended;
}

void enable_fields_of(const ParticleStore& from, ParticleStore& to) {
  for (std::size_t f = 0; f < static_cast<std::size_t>(OptionalField::count); ++f)
    if (from.enabled(static_cast<OptionalField>(f))) to.enable(static_cast<OptionalField>(f));
}

}  // namespace sph
