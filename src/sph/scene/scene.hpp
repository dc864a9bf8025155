#pragma once
// A scene: everything a run needs, read from a YAML scene file (or a built-in one) and checked
// before the run starts. docs/guide/scenes.md describes the file; parse_scene() is the one path from
// text to Scene, and build_scene() the one path from Scene to particles.

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "sph/diagnostics/probes.hpp"
#include "sph/diagnostics/stability_criteria.hpp"
#include "sph/geometry/lattice.hpp"
#include "sph/geometry/shapes.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/scene/expression.hpp"
#include "sph/solver/solver.hpp"

namespace sph {

// A scene that cannot be run; what() names the key and, for files, the line.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class InitialPressure { hydrostatic, zero, field };

struct FluidRegion {
  std::string name;  // for messages: "fluid.0"
  Shape shape;
  std::vector<Shape> except;  // holes: no fluid inside these (a plate or an obstacle in the water)
  Lattice lattice = Lattice::square;
  Expression vx{"0", {}, {"x", "y"}}, vy{"0", {}, {"x", "y"}};  // initial velocity, of x and y
  InitialPressure pressure = InitialPressure::hydrostatic;
  std::optional<Expression> pressure_field;  // of x and y, when pressure is a field
  double surface_y = 0.0;                    // hydrostatic: height of the free surface
  // Each particle moved off its lattice point by up to jitter dp on each axis (uniform,
  // deterministic): a disordered start for stability tests.
  double jitter = 0.0;
};

struct TankWalls {
  Rectangle interior;
  bool closed_top = false;
};
struct SegmentWall {
  Point a, b;  // the wall lies on the right of a -> b (fluid on the left)
};
struct Plate {
  Rectangle solid;
};

struct Wall {
  std::string name;
  std::variant<TankWalls, SegmentWall, Plate> shape;
  int layers = 3;
  // Prescribed velocity of the whole wall, of t (a moving wall or piston); none: fixed.
  std::optional<std::pair<Expression, Expression>> velocity;
};

// A region where fluid leaves the domain (a drain): its mass is counted as drained. With a
// velocity it is an outflow layer (the paper's drain; solver.hpp says how it works), the
// velocity reached after a linear ramp of `ramp` seconds.
struct Outlet {
  std::string name;
  Rectangle region;
  std::optional<std::array<double, 2>> velocity;
  double ramp = 0.0;
};

// An open boundary's buffer zone (boundary/open_boundaries.hpp): an inlet or an outlet, the
// direction the fluid crosses it in, and what is prescribed there (functions of x, y and t);
// what is not is extrapolated from the fluid.
struct Opening {
  std::string name;
  OpeningKind kind = OpeningKind::inlet;
  Rectangle region;
  FlowDirection flow;
  std::optional<std::pair<Expression, Expression>> velocity;
  std::optional<Expression> pressure;
};

struct OutputOptions {
  double interval = 0.01;             // diagnostics row and VTK frame every `interval` seconds
  double probe_interval = 0.0;        // probes also every `probe_interval` seconds; 0: at output times only
  bool vtk = true;
  std::vector<double> picture_times;  // PNG pictures of the particles at these times
  std::vector<std::string> picture_fields = {"pressure"};  // several: side by side in one picture
  std::optional<std::pair<double, double>> picture_range;  // colour range; none: 1st-99th percentile
  bool movie = false;                 // movie.gif: a picture at every output time
};

// A picture's file tags its time to the millisecond (pressure_t0.400.png), so picture times with
// the same tag would write one file: the parser refuses them. Picture times lie in
// [0, max_picture_time), so that the tag stays short enough for a file name.
std::string picture_time_tag(double t);
inline constexpr double max_picture_time = 1e9;  // [s]
// The most pictures pictures.png shows: its memory is bounded however many times a scene asks for.
inline constexpr std::size_t max_sheet_pictures = 12;

// What a scene is compared with, automatically (diagnostics.csv and summary.json).
struct DamBreakAnalysis {  // Martin & Moyce (1952): front and column height
  double L, column_height, wall_x, floor_y;
};
struct TaylorGreenAnalysis {  // decay of the Taylor-Green vortex in a periodic box
  double U, L;
};
struct HydrostaticAnalysis {  // water at rest: p = rho0 g (surface - y)
  double surface_y;
};
struct PoiseuilleAnalysis {  // start-up of plane Poiseuille flow between walls at y0 and y1
  double y0, y1;
};
struct CouetteAnalysis {  // start-up of plane Couette flow: the wall at y1 moves at U along x
  double y0, y1, U;
};
struct EllipticalDropAnalysis {  // a circular drop stretched by (-A0 x, A0 y) into an ellipse
  double A0;
};
struct TankDrainAnalysis {  // a tank drained through an outlet: the outflow rate, the gas breakthrough
  Rectangle intake;         // gas reaching it has broken through (the drain's mouth under the plate)
  Rectangle watched;        // where the lattice is judged on its own (under the plate)
  std::optional<double> after_breakthrough;  // run on this long after it, then stop; none: to end_time
  std::vector<double> pictures_after_breakthrough;  // pictures this long after it [s]
  // The drain: an outflow layer, whose fill says whether the fluid follows it, or an open
  // boundary's outlet, where the fluid's pressure at the inner face says it (a gap at zero
  // pressure: the fluid cannot follow a prescribed rate).
  std::optional<Rectangle> face_band;  // an outlet zone: the fluid within 2 dp of its inner face
  // rho0 times the prescribed outflow velocity times the section [kg/s per unit depth], at time t;
  // empty for a pressure outlet, which prescribes no rate.
  std::function<double(double t)> expected_rate;
  double rate_from;         // the rate is measured from this time [s] (after the ramp and the start-up)
};
using Analysis = std::variant<std::monostate, DamBreakAnalysis, TaylorGreenAnalysis, HydrostaticAnalysis,
                              PoiseuilleAnalysis, CouetteAnalysis, EllipticalDropAnalysis, TankDrainAnalysis>;

struct Scene {
  std::string name;
  std::string description;
  std::string source;      // file path or built-in name
  double dp = 0.0;         // particle spacing [m]
  std::string dp_origin;   // " (from L/resolution, L = 0.1, resolution = 40)" where dp is derived
  double h_over_dp = 0.0;  // smoothing length in units of dp, in the kernel's own convention
  SolverOptions solver;
  std::vector<FluidRegion> fluids;
  std::vector<Wall> walls;
  std::vector<Outlet> outlets;
  std::vector<Opening> openings;
  double end_time = 1.0;
  OutputOptions output;
  Analysis analysis;
  StabilityCriteria stability;
  std::vector<ProbeSpec> probes;  // written to probes.csv at every output time
  // The scene as run (defaults written in, overrides applied): scene_as_run.yaml in the output.
  std::string effective_yaml;
};

// The solid a segment or plate wall occupies (its layers of particles); none for a tank, which is
// judged by its interior.
std::optional<Shape> wall_solid(const Wall& w, double dp);
// The part of that solid a fluid particle has penetrated when inside it: deeper than the wall's
// outer row of particles (its solid less dp/2 on each face, less for a wall under 2 rows), since
// fluid pressed against a wall sits on the solid's face.
std::optional<Shape> wall_penetration_region(const Wall& w, double dp);

// Whether p is inside the region (its shape, outside its holes), and the region's lattice points.
bool region_contains(const FluidRegion& region, Point p);
std::vector<Point> fill_region(const FluidRegion& region, double dp);

// What the parser knows of one key (sph keys prints them): what it takes, its default, and the
// rules its value must meet, as the parser states them when it checks them.
struct KeyInfo {
  std::string takes;     // "number", "one of verlet, leapfrog", "list of mappings", ...
  std::string fallback;  // the default, as text; empty: none (required, or off)
  std::set<std::string> rules;
};
// By the key's dotted path, list indices written N: "walls.N.layers".
using KeyCatalogue = std::map<std::string, KeyInfo>;

// Parses and checks a scene. `source_name` is used in messages ("dam_break.yaml"). Each override
// is "key=value" (--set): key a top-level key, a dotted path into the document ("walls.0.layers"),
// or the name of a parameter. `keys`, if given, receives every key the parser read.
Scene parse_scene(const std::string& yaml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {}, KeyCatalogue* keys = nullptr);

// The particles of a scene: fluid regions filled on their lattice with their initial state, wall
// particles around them. Wall motions are attached to the solver options by the ids they get.
struct BuiltScene {
  ParticleStore particles;
  SolverOptions solver;
};
BuiltScene build_scene(const Scene& scene);

}  // namespace sph
