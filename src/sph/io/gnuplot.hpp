#pragma once
// Plots by gnuplot (a Debian package, installed by scripts/install-deps.sh): a script is written
// beside its data, so a user can rerun or edit it, and run from that folder.

#include <filesystem>
#include <string>

namespace sph::io {

// Runs `gnuplot SCRIPT` inside `dir`, its output silenced; false when gnuplot is missing or fails.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& script);

}  // namespace sph::io
