#pragma once
// Comparing finished runs (sph compare): a Markdown table of their summary.json numbers, and
// their pictures laid side by side.

#include <json/value.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

// A run's summary.json; std::runtime_error naming the file if it is missing or not JSON.
Json::Value read_summary(const std::filesystem::path& run);

// One row per run directory: configuration, stability measures, validation numbers (the dam
// break's against Martin & Moyce, a benchmark's error norms), speed.
std::string comparison_table(const std::vector<std::filesystem::path>& runs);

// The picture `name` (e.g. "pressure_t0.400.png") of every run, side by side, written to `out`.
void compose_pictures(const std::vector<std::filesystem::path>& runs, const std::string& name,
                      const std::filesystem::path& out);

}  // namespace sph
