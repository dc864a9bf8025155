#include "sph/particles/particle_transfer.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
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

namespace {

// Reads the packs one after another into store[at, at + count), growing the store first when
// `grow`; returns the particles read.
std::size_t unpack(ParticleStore& store, std::span<const std::byte> bytes, std::size_t at, bool grow) {
  std::size_t read = 0;
  while (!bytes.empty()) {
    Count count = 0;
    if (bytes.size() < sizeof(Count)) throw std::invalid_argument("particle packs: one cut short before its count");
    std::memcpy(&count, bytes.data(), sizeof(Count));
    bytes = bytes.subspan(sizeof(Count));
    if (!grow && at + count > store.size())
      throw std::invalid_argument("particle packs: " + std::to_string(at + count) + " particles written over a store of " +
                                  std::to_string(store.size()));
    store.for_each_field([&](std::string_view name, auto& values) {
      using Value = typename std::remove_reference_t<decltype(values)>::value_type;
      const std::size_t size = static_cast<std::size_t>(count) * sizeof(Value);
      if (bytes.size() < size) throw std::invalid_argument("particle packs: one cut short in its field '" + std::string(name) + "'");
      if (grow) values.resize(at + count);
      if (count > 0) std::memcpy(values.data() + at, bytes.data(), size);
      bytes = bytes.subspan(size);
    });
    at += count;
    read += count;
  }
  return read;
}

}  // namespace

std::size_t append_packed(ParticleStore& store, std::span<const std::byte> bytes) {
  return unpack(store, bytes, store.size(), true);
}

std::size_t overwrite_packed(ParticleStore& store, std::span<const std::byte> bytes, std::size_t first) {
  return unpack(store, bytes, first, false);
}

void enable_fields_of(const ParticleStore& from, ParticleStore& to) {
  for (std::size_t f = 0; f < static_cast<std::size_t>(OptionalField::count); ++f)
    if (from.enabled(static_cast<OptionalField>(f))) to.enable(static_cast<OptionalField>(f));
}

void move_particles(ParticleStore& store, std::size_t first, std::size_t count, std::size_t to) {
  if (to > first || first + count > store.size()) throw std::invalid_argument("move_particles: a block that does not move back within the store");
  store.for_each_field([&](std::string_view, auto& values) {
    const auto begin = values.begin();
    std::rotate(begin + static_cast<std::ptrdiff_t>(to), begin + static_cast<std::ptrdiff_t>(first),
                begin + static_cast<std::ptrdiff_t>(first + count));
  });
}

}  // namespace sph
