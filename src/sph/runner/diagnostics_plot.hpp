#pragma once
// diagnostics.png, written with every run: conservation and the stability measures of
// diagnostics.csv against time, each limit that judges a measure drawn as a dashed line (drawn by
// gnuplot from diagnostics.gp, kept beside it).

#include <filesystem>

#include "sph/diagnostics/stability_criteria.hpp"

namespace sph {

// Writes diagnostics.gp into `dir` (which holds diagnostics.csv) and runs it; false when gnuplot is
// missing or fails (the script stays).
bool write_diagnostics_plot(const std::filesystem::path& dir, const StabilityCriteria& criteria);

}  // namespace sph
