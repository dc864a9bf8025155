#include "sph/runner/analysis_probe.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <span>
#include <utility>

#include "sph/diagnostics/analytic_solutions.hpp"
#include "sph/diagnostics/dam_break.hpp"
#include "sph/diagnostics/gas_breakthrough.hpp"
#include "sph/solver/solver.hpp"
#include "sph/io/archive.hpp"
#include "sph/io/csv_writer.hpp"
#include "sph/io/file_output.hpp"
#include "sph/io/gnuplot.hpp"

namespace sph {

namespace {

Json::Value comparison_json(const Comparison& c) {
  Json::Value v;
  v["rms"] = c.rms;
  v["max"] = c.max;
  v["points"] = static_cast<Json::UInt64>(c.points);
  v["delay"] = c.delay;
  return v;
}

// Final value and largest absolute value over time of one error column, and the mean absolute
// value over the run's second half (an error that oscillates, as at rest, has a final sample
// anywhere in its swing).
Json::Value error_history(const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                          std::size_t column) {
  Json::Value v;
  double worst = 0.0, late_sum = 0.0;
  std::size_t late = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    worst = std::max(worst, std::abs(values[k][column]));
    if (times[k] < 0.5 * times.back()) continue;
    late_sum += std::abs(values[k][column]);
    ++late;
  }
  v["final"] = values.empty() ? 0.0 : values.back()[column];
  v["final_time"] = times.empty() ? 0.0 : times.back();
  v["max_over_time"] = worst;
  v["mean_over_second_half"] = late > 0 ? late_sum / static_cast<double>(late) : 0.0;
  return v;
}

// front.png and height.png: the run against Martin & Moyce's tables.
constexpr const char* dam_break_plot = R"(# Drawn by sph run; rerun with: gnuplot dam_break.gp (in this folder)
set datafile separator ','
set key autotitle columnhead
set terminal pngcairo size 900,600 font ',12' noenhanced
set grid
set output (ARGC > 0 ? ARG1 : 'front.png')
set title 'Surge front: SPH against Martin & Moyce (1952), Table 2'
set xlabel 'T = t sqrt(2g/L)'; set ylabel 'Z = x / L'
set xrange [0:4]; set yrange [1:4.2]
set key left top
plot 'dam_break_validation.csv' using 1:2 with lines lw 2 title 'SPH', 'martin_moyce_front.csv' using 1:2 with points pt 7 ps 1.4 title 'Martin & Moyce 1952'
set output (ARGC > 1 ? ARG2 : 'height.png')
set title 'Column height at the back wall: SPH against Martin & Moyce (1952), Table 6'
set xlabel 'tau = t sqrt(g/L)'; set ylabel 'H = eta / 2L'
set xrange [0:8]; set yrange [0:1.05]
set key right top
plot 'dam_break_validation.csv' using 3:4 with lines lw 2 title 'SPH', 'martin_moyce_height.csv' using 1:2 with points pt 7 ps 1.4 title 'Martin & Moyce 1952'
)";

// Front and residual column height, compared with Martin & Moyce (1952).
class DamBreakProbe final : public AnalysisProbe {
 public:
  DamBreakProbe(const Scene& scene, const DamBreakAnalysis& a)
      : a_(a), dp_(scene.dp), g_(std::hypot(scene.solver.gravity_x, scene.solver.gravity_y)) {
    geometry_ = {a.L, a.column_height, a.wall_x, a.floor_y,
                 std::get<TankWalls>(scene.walls.front().shape).interior.x1 - a.wall_x};
  }
  std::vector<std::string> columns() const override { return {"front_x", "column_height"}; }
  bool draws_own_plots() const override { return true; }  // front.png, height.png
  std::vector<double> measure(const ParticleStore& s, double) const override {
    const DamBreakState d = measure_dam_break(s, geometry_, dp_);
    return {d.front_x, d.column_height};
  }
  Json::Value summarise(const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                        io::OutputDirectory* out_dir) const override {
    std::vector<double> T, Z, tau, H, front_x;
    for (const auto& row : values) front_x.push_back(row[0]);
    const double undisturbed = back_wall_undisturbed_until(times, front_x, geometry_, dp_, g_);
    std::size_t undisturbed_rows = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      if (times[k] <= undisturbed) undisturbed_rows = k + 1;
      T.push_back(times[k] * std::sqrt(2.0 * g_ / a_.L));
      Z.push_back(values[k][0] / a_.L);
      tau.push_back(times[k] * std::sqrt(g_ / a_.L));
      H.push_back(values[k][1] / a_.column_height);
    }
    if (out_dir) {  // plotted here; scripts/plot_dam_break.sh overlays several runs
      io::CsvWriter sim(out_dir->file("dam_break_validation.csv"), {"T", "Z", "tau", "H"});
      for (std::size_t k = 0; k < T.size(); ++k) sim.write_row({T[k], Z[k], tau[k], H[k]});
      io::CsvWriter front(out_dir->file("martin_moyce_front.csv"), {"T", "Z"});
      for (const ExperimentPoint& e : martin_moyce_front()) front.write_row({e.time, e.value});
      io::CsvWriter height(out_dir->file("martin_moyce_height.csv"), {"tau", "H"});
      for (const ExperimentPoint& e : martin_moyce_height()) height.write_row({e.time, e.value});
      io::run_gnuplot(*out_dir, "dam_break.gp", dam_break_plot, {"front.png", "height.png"});
    }
    const double tank_length = geometry_.tank_length / a_.L;
    Json::Value v;
    v["reference"] = "Martin & Moyce (1952) Phil. Trans. R. Soc. A 244, Tables 2 and 6 (n^2 = 2)";
    v["applicable"] = std::abs(a_.column_height / a_.L - 2.0) < 1e-9;
    if (!v["applicable"].asBool())
      v["note"] = "the tables are for a column of height 2L; this column is " + std::to_string(a_.column_height / a_.L) + " L";
    v["front_vs_T"] = comparison_json(compare(T, Z, martin_moyce_front(), 0.0, tank_length));
    const Comparison delayed = best_delay(T, Z, martin_moyce_front(), 0.5, tank_length);
    v["front_vs_T_best_delay"] = comparison_json(delayed);
    // The height only before the wave reflected at the far wall can have come back.
    const std::span<const double> tau_compared(tau.data(), undisturbed_rows), H_compared(H.data(), undisturbed_rows);
    v["height_compared_until_tau"] = undisturbed_rows ? tau[undisturbed_rows - 1] : 0.0;
    v["height_vs_tau"] = comparison_json(compare(tau_compared, H_compared, martin_moyce_height()));
    // The same physical delay on the tau axis (tau = T / sqrt(2)).
    v["height_vs_tau_same_delay"] = comparison_json(
        compare(tau_compared, H_compared, martin_moyce_height(), delayed.delay / std::sqrt(2.0)));
    v["units"] = "front: Z = x/L against T = t sqrt(2g/L); height: H = eta/(2L) against tau = t sqrt(g/L)";
    return v;
  }

 private:
  DamBreakAnalysis a_;
  DamBreakGeometry geometry_;
  double dp_, g_;
};

// Largest speed against U exp(-8 pi^2 t/Re), and the L2 error of the whole velocity field.
class TaylorGreenProbe final : public AnalysisProbe {
 public:
  TaylorGreenProbe(const Scene& scene, const TaylorGreenAnalysis& a)
      : exact_{a.U, a.L, scene.solver.mu / scene.solver.eos.rho0}, x0_(scene.solver.domain.x_min),
        y0_(scene.solver.domain.y_min) {}
  std::vector<std::string> columns() const override {
    return {"max_speed", "max_speed_exact", "max_speed_error", "velocity_error_l2"};
  }
  std::vector<double> measure(const ParticleStore& s, double t) const override {
    double max_speed = 0.0, err2 = 0.0, ref2 = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != ParticleKind::fluid) continue;
      const auto [u, v] = exact_.velocity(s.x[i] - x0_, s.y[i] - y0_, t);
      max_speed = std::max(max_speed, std::hypot(s.vx[i], s.vy[i]));
      err2 += (s.vx[i] - u) * (s.vx[i] - u) + (s.vy[i] - v) * (s.vy[i] - v);
      ref2 += u * u + v * v;
    }
    const double exact_max = exact_.U * exact_.decay(t);
    return {max_speed, exact_max, max_speed / exact_max - 1.0, ref2 > 0.0 ? std::sqrt(err2 / ref2) : 0.0};
  }
  Json::Value summarise(const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                        io::OutputDirectory*) const override {
    Json::Value v;
    v["reference"] = "Taylor-Green vortex, max speed U exp(-8 pi^2 t / Re)";
    v["reynolds"] = exact_.U * exact_.L / exact_.nu;
    v["max_speed_error"] = error_history(times, values, 2);
    v["velocity_error_l2"] = error_history(times, values, 3);
    return v;
  }

 private:
  TaylorGreen exact_;
  double x0_, y0_;
};

// Pressure against rho0 g (surface - y), and the spurious speed of water that should stay at rest.
class HydrostaticProbe final : public AnalysisProbe {
 public:
  HydrostaticProbe(const Scene& scene, const HydrostaticAnalysis& a)
      : rho0_(scene.solver.eos.rho0),
        background_(scene.solver.eos.background),
        g_(std::hypot(scene.solver.gravity_x, scene.solver.gravity_y)),
        surface_(a.surface_y) {
    depth_ = surface_ - bounding_box(scene.fluids.front().shape).y0;
  }
  std::vector<std::string> columns() const override { return {"pressure_error_l2", "max_speed_over_sqrt_gH"}; }
  std::vector<double> measure(const ParticleStore& s, double) const override {
    double err2 = 0.0, ref2 = 0.0, max_speed = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != ParticleKind::fluid) continue;
      const double exact = rho0_ * g_ * (surface_ - s.y[i]);
      const double p = s.p[i] - background_;
      err2 += (p - exact) * (p - exact);
      ref2 += exact * exact;
      max_speed = std::max(max_speed, std::hypot(s.vx[i], s.vy[i]));
    }
    return {ref2 > 0.0 ? std::sqrt(err2 / ref2) : 0.0, max_speed / std::sqrt(g_ * depth_)};
  }
  Json::Value summarise(const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                        io::OutputDirectory*) const override {
    Json::Value v;
    v["reference"] = "hydrostatic pressure rho0 g (surface - y), fluid at rest";
    v["pressure_error_l2"] = error_history(times, values, 0);
    v["max_speed_over_sqrt_gH"] = error_history(times, values, 1);
    return v;
  }

 private:
  double rho0_, background_, g_, surface_, depth_;
};

// Velocity profile of a channel flow from rest against its start-up series (Morris, Fox & Zhu
// 1997): Poiseuille's, driven by the body force, or Couette's, by the moving wall.
template <class Exact>
class ChannelStartupProbe final : public AnalysisProbe {
 public:
  ChannelStartupProbe(Exact exact, std::string reference) : exact_(exact), reference_(std::move(reference)) {}
  std::vector<std::string> columns() const override { return {"velocity_error_l2", "centre_velocity", "centre_velocity_exact"}; }
  std::vector<double> measure(const ParticleStore& s, double t) const override {
    double err2 = 0.0, count = 0.0, centre = 0.0, centre_count = 0.0;
    const double mid = exact_.y0 + 0.5 * exact_.L;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != ParticleKind::fluid) continue;
      const double u = exact_.velocity(s.y[i], t);
      err2 += (s.vx[i] - u) * (s.vx[i] - u) + s.vy[i] * s.vy[i];
      count += 1.0;
      if (std::abs(s.y[i] - mid) < 0.05 * exact_.L) {
        centre += s.vx[i];
        centre_count += 1.0;
      }
    }
    // Normalised by the steady peak, so the error is meaningful from t = 0 on.
    return {std::sqrt(err2 / std::max(count, 1.0)) / exact_.steady_peak(), centre / std::max(centre_count, 1.0),
            exact_.velocity(mid, t)};
  }
  Json::Value summarise(const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                        io::OutputDirectory*) const override {
    Json::Value v;
    v["reference"] = reference_;
    v["steady_peak_velocity"] = exact_.steady_peak();
    v["velocity_error_l2"] = error_history(times, values, 0);
    return v;
  }

 private:
  Exact exact_;
  std::string reference_;
};

// The drop's semi-axes against Monaghan's ellipse. Each is measured by the fluid's second moment
// about its centre of mass, relative to the initial lattice's: the exact flow is a linear map
// (x, y) -> (a x, b y) / R, under which sum m y^2 grows exactly as b^2, so a lattice that moved
// with it would measure no error at any resolution (the outermost particle's extent would carry
// the lattice's own offset from the circle).
class EllipticalDropProbe final : public AnalysisProbe {
 public:
  EllipticalDropProbe(const Scene& scene, const EllipticalDropAnalysis& a)
      : exact_{a.A0}, initial_(moments(build_scene(scene).particles)) {}
  std::vector<std::string> columns() const override {
    return {"semi_major_axis", "semi_major_axis_exact", "semi_major_axis_error", "semi_minor_axis_error"};
  }
  std::vector<double> measure(const ParticleStore& s, double t) const override {
    const auto [xx, yy] = moments(s);
    const double a = std::sqrt(xx / initial_[0]), b = std::sqrt(yy / initial_[1]);
    const auto [a_exact, b_exact] = exact_.semi_axes(t);
    return {b, b_exact, b / b_exact - 1.0, a / a_exact - 1.0};
  }
  Json::Value summarise(const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                        io::OutputDirectory*) const override {
    Json::Value v;
    v["reference"] = "elliptical drop, Monaghan (1994): semi-axes from the ODE f' = f^2 (b^2 - a^2)/(a^2 + b^2), a' = f a";
    v["units"] = "semi-axes over the initial radius; errors relative to the exact semi-axis";
    v["semi_major_axis_error"] = error_history(times, values, 2);
    v["semi_minor_axis_error"] = error_history(times, values, 3);
    return v;
  }

 private:
  // sum m (x - x_c)^2 and sum m (y - y_c)^2 over the fluid, about its centre of mass.
  static std::array<double, 2> moments(const ParticleStore& s) {
    double m = 0.0, mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == ParticleKind::fluid) m += s.m[i], mx += s.m[i] * s.x[i], my += s.m[i] * s.y[i];
    const double xc = mx / m, yc = my / m;
    double xx = 0.0, yy = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == ParticleKind::fluid)
        xx += s.m[i] * (s.x[i] - xc) * (s.x[i] - xc), yy += s.m[i] * (s.y[i] - yc) * (s.y[i] - yc);
    return {xx, yy};
  }
  EllipticalDrop exact_;
  std::array<double, 2> initial_;
};

// The outflow rate against rho0 V times the drain's section, and the moment the gas breaks
// through to the intake (gas_breakthrough.hpp), with the liquid left then. Whether the fluid
// follows the drain: an outflow layer's fill, or the fluid's pressure at an outlet zone's face.
class TankDrainProbe final : public AnalysisProbe {
 public:
  TankDrainProbe(const Scene& scene, const TankDrainAnalysis& a)
      : a_(a), rho0_(scene.solver.eos.rho0), void_gap_(scene.stability.void_gap), clump_distance_(scene.stability.clump_distance) {
    if (!a_.face_band)
      for (const Outlet& o : scene.outlets)
        if (o.velocity) layers_.push_back(o.region);
  }
  std::vector<std::string> columns() const override {
    return {"gas_at_intake", "fluid_volume", a_.face_band ? "drain_pressure" : "layer_fill", "watched_fill", "watched_clumped"};
  }
  std::vector<double> measure(const ParticleStore& s, double) const override {
    double volume = 0.0, layer_mass = 0.0, layer_area = 0.0, watched_volume = 0.0, face_pressure = 0.0;
    std::size_t at_face = 0;
    std::vector<std::size_t> watched;
    const Rectangle& w = a_.watched;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] == ParticleKind::fluid) volume += s.m[i] / rho0_;
      if (s.kind[i] == ParticleKind::outlet) layer_mass += s.m[i];
      if (s.kind[i] == ParticleKind::fluid && contains(w, {s.x[i], s.y[i]})) {
        watched_volume += s.m[i] / rho0_;
        watched.push_back(i);
      }
      if (a_.face_band && s.kind[i] == ParticleKind::fluid && contains(*a_.face_band, {s.x[i], s.y[i]})) {
        face_pressure += s.p[i];
        ++at_face;
      }
    }
    for (const Rectangle& r : layers_) layer_area += r.width() * r.height();
    // No fluid at the face: a gap, at the pressure of the gas (zero).
    const double follows = a_.face_band ? (at_face ? face_pressure / static_cast<double>(at_face) : 0.0) : layer_mass / (rho0_ * layer_area);
    return {gas_reaches(s, rho0_, void_gap_, a_.intake) ? 1.0 : 0.0, volume, follows,
            watched_volume / (w.width() * w.height()), clumped_share(s, watched)};
  }
  std::optional<std::string> finished(double t, const std::vector<double>& row) override {
    if (!breakthrough_ && row[0] > 0.0) {
      breakthrough_ = t;
      for (double after : a_.pictures_after_breakthrough) pictures_.push_back(t + after);
    }
    if (!breakthrough_ || !a_.after_breakthrough || t < *breakthrough_ + *a_.after_breakthrough - 1e-12) return std::nullopt;
    char text[120];
    std::snprintf(text, sizeof text, "stopped %.3g s after the gas broke through to the intake at t = %.4g s",
                  *a_.after_breakthrough, *breakthrough_);
    return std::string(text);
  }
  std::vector<double> picture_times() override { return std::exchange(pictures_, {}); }
  void persist(io::Archive& archive) override {
    archive.section("tank drain");
    archive(breakthrough_, pictures_);
    const auto picture_time = [](double t) { return t >= 0.0 && t < max_picture_time; };
    if ((breakthrough_ && !std::isfinite(*breakthrough_)) || !std::all_of(pictures_.begin(), pictures_.end(), picture_time))
      archive.refuse("a breakthrough time that is not finite, or a picture time outside [0, 1e9) s");
  }
  Json::Value summarise(const std::vector<double>& times, const std::vector<std::vector<double>>& values,
                        io::OutputDirectory*) const override {
    Json::Value v;
    v["reference"] = a_.face_band ? "outflow rho0 V b prescribed at the outlet zone; gas breakthrough: gas above the surface reaches the intake"
                                  : "outflow rho0 V b of the outflow layer; gas breakthrough: gas above the surface reaches the intake";
    std::size_t end = times.size() - 1;  // the rate is measured up to the breakthrough
    for (std::size_t k = 0; k < times.size(); ++k)
      if (values[k][0] > 0.0) {
        end = k;
        v["breakthrough_time"] = times[k];
        v["fluid_volume_at_breakthrough"] = values[k][1];
        v["fluid_volume_fraction_at_breakthrough"] = values[k][1] / values.front()[1];
        break;
      }
    v["broke_through"] = v.isMember("breakthrough_time");
    // From rate_from, up to the breakthrough, and up to the drain's starving: a layer's fill below
    // min_outflow_layer_fill, or no pressure left at a zone's face (the fluid no longer follows
    // it), the pressure's mean over the last pressure_window (its acoustic noise is larger than
    // the head near the end).
    std::size_t start = 0;
    while (start < end && times[start] < a_.rate_from) ++start;
    const auto fed = [&](std::size_t k) {
      if (!a_.face_band) return values[k][2] >= min_outflow_layer_fill;
      double sum = 0.0;
      for (std::size_t j = k + 1; j-- > 0 && times[j] > times[k] - pressure_window;) sum += values[j][2];
      return sum > 0.0;
    };
    std::size_t fed_until = start;
    while (fed_until < end && fed(fed_until + 1)) ++fed_until;
    if (fed_until < end) {
      v["starved_at"] = times[fed_until + 1];
      v["fluid_volume_when_starved"] = values[fed_until + 1][1];
    }
    const auto rate = [&](std::size_t from, std::size_t to) { return rho0_ * (values[from][1] - values[to][1]) / (times[to] - times[from]); };
    // The prescribed rate's mean over [from, to] (trapezoidal over the output times).
    const auto expected = [&](std::size_t from, std::size_t to) {
      double sum = 0.0;
      for (std::size_t k = from; k < to; ++k) sum += 0.5 * (a_.expected_rate(times[k]) + a_.expected_rate(times[k + 1])) * (times[k + 1] - times[k]);
      return sum / (times[to] - times[from]);
    };
    if (a_.expected_rate) v["expected_rate"] = end > start ? expected(start, end) : a_.expected_rate(times[end]);
    if (end > start) {
      double follows = 0.0, least = values[start][2];
      for (std::size_t k = start; k <= end; ++k) follows += values[k][2], least = std::min(least, values[k][2]);
      v["outflow_rate"] = rate(start, end);
      if (a_.expected_rate) v["outflow_rate_over_expected"] = rate(start, end) / v["expected_rate"].asDouble();
      v["outflow_rate_from"] = times[start];
      v["outflow_rate_to"] = times[end];
      v[a_.face_band ? "mean_drain_pressure" : "mean_layer_fill"] = follows / static_cast<double>(end - start + 1);
      if (a_.face_band) v["min_drain_pressure"] = least;
    }
    if (fed_until > start && a_.expected_rate) {
      const double share = rate(start, fed_until) / expected(start, fed_until);
      v["fed_outflow_rate_over_expected"] = share;
      v["fed_outflow_rate_to"] = times[fed_until];
      v["outflow_rate_tolerance"] = rate_tolerance;
      v["fed_outflow_rate_within_tolerance"] = std::abs(share - 1.0) <= rate_tolerance;
    }
    // The watched region up to the breakthrough: its emptiest and its most clumped.
    double emptiest = 1.0, most_clumped = 0.0;
    for (std::size_t k = 0; k <= end; ++k) emptiest = std::min(emptiest, values[k][3]), most_clumped = std::max(most_clumped, values[k][4]);
    v["watched_min_fill"] = emptiest;
    v["watched_max_clumped"] = most_clumped;
    v["units"] = a_.face_band ? "rates in kg/s and volumes in m^2, per metre of depth; pressures in Pa"
                              : "rates in kg/s and volumes in m^2, per metre of depth";
    return v;
  }

 private:
  // The share of `watched` whose nearest particle (of any kind) is closer than clump_distance
  // times the pair's spacing, as the global clumped_fraction judges it.
  double clumped_share(const ParticleStore& s, const std::vector<std::size_t>& watched) const {
    if (watched.empty()) return 0.0;
    // The particles near the watched region, no farther than the coarsest spacing.
    double reach = 0.0;
    for (std::size_t j = 0; j < s.size(); ++j) reach = std::max(reach, particle_spacing(s.m[j], rho0_));
    const Rectangle& w = a_.watched;
    std::vector<std::size_t> near;
    for (std::size_t j = 0; j < s.size(); ++j)
      if (s.x[j] > w.x0 - reach && s.x[j] < w.x1 + reach && s.y[j] > w.y0 - reach && s.y[j] < w.y1 + reach) near.push_back(j);
    std::size_t clumped = 0;
    for (const std::size_t i : watched) {
      const double s_i = particle_spacing(s.m[i], rho0_);
      for (const std::size_t j : near) {
        const double pair = 0.5 * (s_i + particle_spacing(s.m[j], rho0_));
        if (j != i && std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]) < clump_distance_ * pair) {
          ++clumped;
          break;
        }
      }
    }
    return static_cast<double>(clumped) / static_cast<double>(watched.size());
  }

  static constexpr double rate_tolerance = 0.05;  // of rho0 V b
  static constexpr double pressure_window = 0.1;  // [s]
  TankDrainAnalysis a_;
  double rho0_, void_gap_, clump_distance_;
  std::vector<Rectangle> layers_;
  std::optional<double> breakthrough_;
  std::vector<double> pictures_;  // asked for, not yet handed over
};

}  // namespace

std::unique_ptr<AnalysisProbe> make_analysis_probe(const Scene& scene) {
  return std::visit(
      [&](const auto& a) -> std::unique_ptr<AnalysisProbe> {
        using A = std::decay_t<decltype(a)>;
        if constexpr (std::is_same_v<A, DamBreakAnalysis>) return std::make_unique<DamBreakProbe>(scene, a);
        if constexpr (std::is_same_v<A, TaylorGreenAnalysis>) return std::make_unique<TaylorGreenProbe>(scene, a);
        if constexpr (std::is_same_v<A, HydrostaticAnalysis>) return std::make_unique<HydrostaticProbe>(scene, a);
        const auto nu = [&] { return scene.solver.mu / scene.solver.eos.rho0; };
        if constexpr (std::is_same_v<A, PoiseuilleAnalysis>)
          return std::make_unique<ChannelStartupProbe<PoiseuilleStartup>>(
              PoiseuilleStartup{a.y0, a.y1 - a.y0, scene.solver.gravity_x, nu()},
              "plane Poiseuille start-up, Morris, Fox & Zhu (1997) series; error RMS / steady peak velocity");
        if constexpr (std::is_same_v<A, CouetteAnalysis>)
          return std::make_unique<ChannelStartupProbe<CouetteStartup>>(
              CouetteStartup{a.y0, a.y1 - a.y0, a.U, nu()}, "plane Couette start-up, series solution; error RMS / wall speed");
        if constexpr (std::is_same_v<A, EllipticalDropAnalysis>) return std::make_unique<EllipticalDropProbe>(scene, a);
        if constexpr (std::is_same_v<A, TankDrainAnalysis>) return std::make_unique<TankDrainProbe>(scene, a);
        return nullptr;
      },
      scene.analysis);
}

}  // namespace sph
