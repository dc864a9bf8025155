#include "sph/scene/size_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <system_error>

#include "sph/geometry/lattice.hpp"
#include "sph/geometry/shapes.hpp"
#include "sph/kernels/kernels.hpp"

namespace sph {

namespace {

// Bytes of a run per particle: 310 for the fields and buffers, 3.5 per neighbour (the list) and 8
// more per neighbour for each kernel column the search stores (pair_data: store), by
// pi (reach / dp)^2 neighbours: fitted to the peak RSS of the plain dam break at 10^6 particles
// with the Wendland and the Gaussian kernels (docs/reports/performance.md#peak-memory).
constexpr double bytes_per_particle = 310.0, bytes_per_neighbour = 3.5, bytes_per_stored_column = 8.0;
// Lists kept with a skin (neighbour_skin): the positions, h and ids the candidates were searched
// at and their first slot and count (44 B), and 6.1 B a candidate ((1 + skin)^2 as many as the
// neighbours): their index with the search's headroom, and the room the filtered lists take in
// their order. Fitted to the 230 B a particle more that skin 0.2 took at 10^6
// (docs/reports/performance.md#neighbour-lists-kept-with-a-skin); AKDE keeps its pilot lists' too.
constexpr double bytes_per_candidate = 6.1, bytes_per_kept_particle = 44.0;
// A VTK frame, zlib-compressed, with a margin over the default dam break's.
constexpr double vtk_bytes_per_particle = 100.0;
constexpr double picture_bytes = 150e3, movie_frame_bytes = 30e3, row_bytes = 1e3;
// The sheet (pictures.png) tiles at most max_sheet_pictures, each 900 pixels wide a field and at
// most as tall (3 bytes a pixel), held three times while it is drawn: the pictures read back, the
// sheet, and its PNG encoded in memory.
constexpr double picture_pixels = 900.0 * 900.0;

std::string format_bytes(double bytes) {
  char text[32];
  if (bytes >= 1e9) std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  else std::snprintf(text, sizeof text, "%.3g MB", bytes / 1e6);
  return text;
}

double wall_count(const Wall& w, double dp) {
  const double layers = w.layers;
  if (const auto* tank = std::get_if<TankWalls>(&w.shape)) {
    const Rectangle& r = tank->interior;
    const double ring = 2 * (r.height() + layers * dp) + r.width() + 2 * layers * dp;  // sides and bottom, with corners
    return layers * (ring + (tank->closed_top ? r.width() + 2 * layers * dp : 0.0)) / dp;
  }
  if (const auto* seg = std::get_if<SegmentWall>(&w.shape)) return layers * (std::hypot(seg->b.x - seg->a.x, seg->b.y - seg->a.y) / dp + 1);
  const Rectangle& plate = std::get<Plate>(w.shape).solid;
  return (plate.width() / dp + 1) * (plate.height() / dp + 1);
}

}  // namespace

RunEstimate estimate_run(const Scene& scene) {
  RunEstimate e;
  const double dp = scene.dp;
  double fluid_area = 0.0;
  for (const FluidRegion& f : scene.fluids) {
    double a = area(f.shape);
    for (const Shape& hole : f.except) a -= area(hole);
    fluid_area += std::max(a, 0.0);
    e.fluid_particles += std::max(a, 0.0) / lattice_cell_area(dp, f.lattice);
  }
  double largest_wall = 0.0;
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const double n = wall_count(scene.walls[k], dp);
    e.wall_particles += n;
    if (n > largest_wall) {
      largest_wall = n;
      if (n > e.fluid_particles) e.memory_key = "walls." + std::to_string(k) + ".layers";
    }
  }
  for (const Outlet& o : scene.outlets)
    if (o.velocity) e.outlet_particles += (o.region.width() / dp + 1) * (o.region.height() / dp + 1);
  for (const Opening& o : scene.openings) e.buffer_particles += (o.region.width() / dp + 1) * (o.region.height() / dp + 1);
  if (scene.solver.refinement) {
    double zone_area = 0.0;
    for (const Shape& z : scene.solver.refinement->zones) zone_area += area(z);
    const double daughters = std::pow(4.0, scene.solver.refinement->max_level);  // 4 a split, per level
    e.split_daughters = std::min(zone_area, fluid_area) / (dp * dp) * (daughters - 1.0);
  }
  const double reach = kernel_support(scene.solver.kernel) * scene.h_over_dp;  // in dp
  e.neighbours = std::numbers::pi * reach * reach;
  const SolverOptions& o = scene.solver;
  const double stored_columns =
      o.pair_data == PairData::store
          ? 1.0 + (o.artificial_pressure || (o.shifting && o.shifting->R > 0.0)) +
                (o.density == DensityForm::summation)
          : 0.0;
  const double pictures = static_cast<double>(scene.output.picture_times.size());
  const double tiles = std::min(pictures, static_cast<double>(max_sheet_pictures)) * static_cast<double>(scene.output.picture_fields.size());
  e.picture_bytes = pictures > 1 ? 3.0 * tiles * picture_pixels * 3.0 : 0.0;
  const double kept_lists = o.neighbour_skin > 0.0 ? (o.smoothing_length.form == SmoothingLengthForm::akde ? 2.0 : 1.0) : 0.0;
  e.kept_bytes = e.particles() * kept_lists * (bytes_per_kept_particle + bytes_per_candidate * (1.0 + o.neighbour_skin) * (1.0 + o.neighbour_skin) * e.neighbours);
  e.memory_bytes = e.particles() * (bytes_per_particle + (bytes_per_neighbour + bytes_per_stored_column * stored_columns) * e.neighbours) +
                   e.kept_bytes + e.picture_bytes;
  e.memory_recomputed = e.particles() * (bytes_per_particle + bytes_per_neighbour * e.neighbours) + e.picture_bytes;
  // h = 1.3 dp gives 21 - 48 neighbours; far more, and h_over_dp is what to change.
  if (e.memory_key.empty()) e.memory_key = e.neighbours > 150 ? "h_over_dp" : "dp";
  char reason[200];
  std::snprintf(reason, sizeof reason, "%.3g particles (%.3g fluid, %.3g wall%s) with %.0f neighbours each", e.particles(),
                e.fluid_particles, e.wall_particles, e.split_daughters > 0 ? ", and daughters of splits" : "", e.neighbours);
  e.memory_reason = reason;
  if (e.memory_key == "dp") {
    std::snprintf(reason, sizeof reason, "; dp = %.3g m", dp);
    e.memory_reason += reason + scene.dp_origin;
  }

  e.frames = std::floor(scene.end_time / scene.output.interval + 1e-9) + 1.0;
  e.disk_bytes = e.frames * (row_bytes + (scene.output.vtk ? vtk_bytes_per_particle * e.particles() : 0.0) +
                             (scene.output.movie ? movie_frame_bytes : 0.0)) +
                 static_cast<double>((scene.output.picture_times.size() + 1) * scene.output.picture_fields.size()) * picture_bytes;
  return e;
}

double available_memory_bytes() {
  // SPH_MEMORY_BUDGET_GB: less than the machine has (a shared machine; the fuzzers).
  double budget = std::numeric_limits<double>::infinity();
  if (const char* gb = std::getenv("SPH_MEMORY_BUDGET_GB"); gb && std::strtod(gb, nullptr) > 0) budget = std::strtod(gb, nullptr) * 1e9;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kilobytes = 0;
  while (meminfo >> key >> kilobytes) {
    if (key == "MemAvailable:") return std::min(budget, kilobytes * 1024.0);
    meminfo.ignore(256, '\n');
  }
  return budget;  // the machine's unknown
}

double available_disk_bytes(const std::filesystem::path& dir) {
  std::filesystem::path existing = std::filesystem::absolute(dir);
  while (!existing.empty() && !std::filesystem::exists(existing) && existing != existing.parent_path()) existing = existing.parent_path();
  std::error_code ec;
  const std::filesystem::space_info space = std::filesystem::space(existing, ec);
  return ec ? std::numeric_limits<double>::infinity() : static_cast<double>(space.available);
}

void refuse_if_too_big(const RunEstimate& e, double memory_bytes, double disk_bytes) {
  if (e.memory_bytes > memory_bytes && e.memory_recomputed <= memory_bytes)
    throw SceneError("'pair_data': the run would need about " + format_bytes(e.memory_bytes) + " of memory (" +
                     e.memory_reason + ", their kernel values stored) and " + format_bytes(memory_bytes) +
                     " is available; with pair_data: recompute" + (e.kept_bytes > 0.0 ? " and neighbour_skin: 0" : "") +
                     " it would need about " + format_bytes(e.memory_recomputed));
  if (e.memory_bytes > memory_bytes)
    throw SceneError("'" + e.memory_key + "': the run would need about " + format_bytes(e.memory_bytes) + " of memory (" +
                     e.memory_reason + ") and " + format_bytes(memory_bytes) + " is available");
  if (e.disk_bytes > disk_bytes) {
    char frames[64];
    std::snprintf(frames, sizeof frames, "%.3g output times", e.frames);
    throw SceneError(std::string("'output_interval': the output would take about ") + format_bytes(e.disk_bytes) + " (" + frames +
                     (e.frames > 1 ? ", end_time / output_interval" : "") + ") and only " + format_bytes(disk_bytes) +
                     " may be written (the free space, or --disk-budget): a larger output_interval, or vtk: off");
  }
}

}  // namespace sph
