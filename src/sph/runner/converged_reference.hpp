#pragma once
// The dam break against a converged reference instead of the experiment: each run of a
// configuration compared with the finest run of the same configuration (a study's curve over
// resolution), by the RMS difference of its front, its column height and its far-wall pressure
// over the output times both have. The reference's own error is estimated as Richardson's: each
// run taken to be off the converged answer by C dp^p, the differences fitted as
// C (dp^p - dp_finest^p) (observed_order.hpp), the finest is off by C dp_finest^p.

#include <json/value.h>

#include <filesystem>
#include <vector>

namespace sph {

struct ResolvedRun {
  std::filesystem::path dir;  // holds dam_break_validation.csv and probes.csv
  double dp;
};

// For each run (any order), validation.converged's part: front_rms and height_rms (in L and 2L,
// the tables' units), far_wall_pressure_rms (relative to the reference's RMS pressure, at the
// first probe whose name starts far_wall), each with the reference's folder, its estimated error
// and the order the estimate used; null for a run whose files are missing. Fewer than two runs
// with files: all null.
std::vector<Json::Value> converged_dam_break_errors(const std::vector<ResolvedRun>& runs);

}  // namespace sph
