#pragma once
// A scene: everything a run needs, read from a YAML scene file (or a built-in one) and checked
// before the run starts. scene_schema.md in docs/ describes the file; parse_scene() is the one
// path from text to Scene, and build_particles() the one path from Scene to particles.

#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "sph/particles/particle_store.hpp"
#include "sph/geometry/lattice.hpp"
#include "sph/solver/solver.hpp"

namespace sph {

// A scene that cannot be run; what() names the key and, for files, the line.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class InitialPressure { hydrostatic, zero };

struct FluidRegion {
  std::string name;  // for messages: "fluid[0]"
  Rectangle shape;
  InitialPressure pressure = InitialPressure::hydrostatic;
  double vx = 0.0, vy = 0.0;
};

struct TankWall {
  std::string name;
  Rectangle interior;
  int layers = 3;
  bool closed_top = false;
};

struct OutputOptions {
  double interval = 0.01;           // diagnostics row and VTK frame every `interval` seconds
  bool vtk = true;
  std::vector<double> picture_times;  // PNG pictures of the particles at these times
  std::string picture_field = "pressure";
};

// The dam-break measurements and their comparison with Martin & Moyce (1952).
struct DamBreakAnalysis {
  double L;            // column width [m]
  double column_height;
  double wall_x;       // the wall behind the column
  double floor_y;
};

struct Scene {
  std::string name;
  std::string description;
  std::string source;  // file path or "built-in"
  double dp = 0.0;        // particle spacing [m]
  double h_over_dp = 0.0; // smoothing length in units of dp, in the kernel's own convention
  SolverOptions solver;
  std::vector<FluidRegion> fluids;
  std::vector<TankWall> walls;
  double end_time = 1.0;
  OutputOptions output;
  std::optional<DamBreakAnalysis> dam_break;
};

// Parses and checks a scene. `source_name` is used in messages ("dam_break.yaml"). Each override
// is "key=value" (--set): key a top-level key, a dotted path into the document ("walls.0.layers"),
// or the name of a parameter.
Scene parse_scene(const std::string& yaml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides = {});

// The particles of a scene: fluid regions filled on the dp lattice with their initial state,
// wall particles around them.
ParticleStore build_particles(const Scene& scene);

}  // namespace sph
