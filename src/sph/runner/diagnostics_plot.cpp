#include "sph/runner/diagnostics_plot.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "sph/io/file_output.hpp"
#include "sph/io/gnuplot.hpp"

namespace sph {

namespace {

// One panel: a title, its series ("column" or a gnuplot expression of column('...')) with
// their titles, and optionally a limit.
std::string panel(const std::string& title, const std::vector<std::pair<std::string, std::string>>& series,
                  double limit = 0.0, bool log_y = false) {
  std::string p = "set title '" + title + "'\n" + (log_y ? "set logscale y\n" : "unset logscale y\n") + "plot ";
  bool first = true;
  for (const auto& [expression, name] : series) {
    const std::string e = expression;
    const std::string y = e.find('(') == std::string::npos ? "(column('" + e + "'))" : "(" + e + ")";
    p += std::string(first ? "" : ", ") + "'diagnostics.csv' using (column('t')):" + y + " with lines lw 1.5 title '" + name + "'";
    first = false;
  }
  if (limit > 0.0) p += ", " + io::format_double(limit) + " with lines dt 2 lc rgb 'red' title 'limit'";
  return p + "\n";
}

// The script's start: a multiplot of rows x columns panels drawn into NAME.png.
std::string preamble(const std::string& name, int rows, int columns, const std::string& title) {
  return "# Drawn by sph run from diagnostics.csv; rerun with: gnuplot " + name + ".gp (in this folder)\n"
         "set terminal pngcairo size " + std::to_string(500 * columns) + "," + std::to_string(333 * rows) +
         " font ',10' noenhanced\nset output '" + name + ".png'\n"
         "set datafile separator ','\nset datafile columnheaders\nset grid\nset key top left font ',9'\n"
         "set xlabel 't [s]'\nset multiplot layout " + std::to_string(rows) + "," + std::to_string(columns) +
         " title '" + title + "'\n";
}

}  // namespace

bool write_analysis_plot(const std::filesystem::path& dir, const std::vector<std::string>& columns) {
  auto has = [&](const std::string& c) { return std::find(columns.begin(), columns.end(), c) != columns.end(); };
  const std::string exact = "_exact";
  std::string panels;
  int count = 0;
  for (const std::string& c : columns) {
    if (c.size() > exact.size() && c.ends_with(exact) && has(c.substr(0, c.size() - exact.size()))) continue;
    std::vector<std::pair<std::string, std::string>> series{{c, "SPH"}};
    if (has(c + exact)) series.emplace_back(c + exact, "exact");
    panels += panel(c, series);
    ++count;
  }
  if (count == 0) return false;
  const int per_row = std::min(count, 3);
  io::write_file_atomic(dir / "analysis.gp", preamble("analysis", (count + per_row - 1) / per_row, per_row,
                                                      "What the analysis measures (summary.json: validation)") +
                                                 panels + "unset multiplot\n");
  return io::run_gnuplot(dir, "analysis.gp");
}

bool write_diagnostics_plot(const std::filesystem::path& dir, const StabilityCriteria& c) {
  std::string gp = preamble("diagnostics", 3, 3, "Conservation and stability measures (docs/stability.md)");
  gp += panel("fluid energy [J/m]", {{"kinetic_energy", "kinetic"}, {"potential_energy", "potential"},
                                     {"column('kinetic_energy') + column('potential_energy')", "total"}});
  gp += panel("fluid mass [kg/m]", {{"mass", "in the fluid"}, {"drained_mass", "drained"}});
  gp += panel("density error |rho/rho0 - 1|", {{"max_density_error", "max"}, {"mean_density_error", "mean"}},
              c.max_density_error, true);
  gp += panel("density noise (RMS, / rho0)", {{"density_noise", "density noise"}}, c.max_density_noise);
  gp += panel("kernel-sum spread (full-support fluid)", {{"kernel_sum_spread", "spread"}}, c.max_kernel_sum_spread);
  gp += panel("closest pair / dp_ij", {{"min_pair_distance_over_dp", "min pair distance"}});
  gp += panel("clumped share (nearest < " + io::format_double(c.clump_distance) + " dp_ij)", {{"clumped_fraction", "clumped"}},
              c.max_clumped_fraction);
  gp += panel("interior fluid at voids (> " + io::format_double(c.void_gap) + " spacings)", {{"void_fraction", "voids"}},
              c.max_void_fraction);
  gp += panel("particles", {{"fluid_particles", "fluid"}, {"removed_particles", "removed"}, {"wall_penetrations", "in walls"}});
  gp += "unset multiplot\n";
  io::write_file_atomic(dir / "diagnostics.gp", gp);
  return io::run_gnuplot(dir, "diagnostics.gp");
}

}  // namespace sph
