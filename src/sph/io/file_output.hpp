#pragma once
// The file-system floor of the writers: every output file goes through here, so that every
// failure reads the same ("cannot <do what> '<path>': <OS reason>") and a run that stops at any
// moment leaves whole files behind, never half-written ones.

#include <filesystem>
#include <string>
#include <string_view>

namespace sph::io {

// Creates `dir` and its parents if missing. Throws std::runtime_error naming the path and the OS
// reason if it cannot be created or exists as something other than a directory.
void ensure_directory(const std::filesystem::path& dir);

// Writes `bytes` to `path` atomically: to `path` + ".tmp" first, then renamed over `path`, so a
// reader (or a run killed mid-write) sees either the old file or the new one. Creates the parent
// directory. Throws std::runtime_error naming the path and the OS reason.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// Throws std::runtime_error("sph::io: cannot <what> '<path>': <strerror(error)>").
[[noreturn]] void throw_os_error(std::string_view what, const std::filesystem::path& path, int error);

// Shortest decimal text that reads back to exactly `value` (std::to_chars): full double
// precision without trailing noise ("0.1", not "0.10000000000000001"); "nan", "inf", "-inf".
std::string format_double(double value);

}  // namespace sph::io
