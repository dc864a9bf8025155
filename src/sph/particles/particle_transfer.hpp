#pragma once
// Particles as bytes, every field with them: what one process of a distributed run
// (distributed/) sends another, its particles that migrate and the copies of its halo. The bytes
// hold the store's allocated fields in for_each_field's order, so a store with the same fields
// enabled reads them back; ids travel with the particles.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sph/particles/particle_store.hpp"

namespace sph {

// Appends the particles `which` (indices into `store`), every allocated field, to `bytes`.
void pack_particles(const ParticleStore& store, std::span<const std::uint32_t> which, std::vector<std::byte>& bytes);

// Appends to `store` the particles of one or more packs laid end to end; returns how many. Throws
// std::invalid_argument when the bytes are not whole packs of this store's fields.
std::size_t append_packed(ParticleStore& store, std::span<const std::byte> bytes);

// Writes the particles of the packs over store[first, first + their count), every field; returns
// how many. Throws std::invalid_argument when they are not whole packs or do not fit.
std::size_t overwrite_packed(ParticleStore& store, std::span<const std::byte> bytes, std::size_t first);

// Moves store[first, first + count) to `to` (to <= first), every field, shifting the particles
// between after them: a process's new particles, appended, join its own before its halo.
void move_particles(ParticleStore& store, std::size_t first, std::size_t count, std::size_t to);

// Enables in `to` every optional field `from` has.
void enable_fields_of(const ParticleStore& from, ParticleStore& to);

}  // namespace sph
