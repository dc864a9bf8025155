// parse_scene: YAML text + --set overrides -> a checked Scene. The schema is the order of the reads
// below; docs/scenes.md describes it for users.
#include <cmath>
#include <limits>

#include "sph/scene/scene.hpp"
#include "sph/scene/scene_reader.hpp"

namespace sph {

namespace {

YAML::Node load_yaml(const std::string& text, const std::string& source_name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

// Applies one --set key=value to the document; returns the dotted key it set.
std::string apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set " + assignment + ": expected key=value (for example --set kernel=cubic)");
  std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw SceneError("--set " + assignment + ": value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // A bare parameter name sets the parameter.
  if (parts.size() == 1 && root["parameters"].IsMap() && root["parameters"][parts[0]].IsDefined()) {
    root["parameters"][parts[0]] = value;
    return "parameters." + parts[0];
  }
  YAML::Node node = root;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    if (node.IsSequence()) {
      char* end = nullptr;
      const unsigned long index = std::strtoul(parts[k].c_str(), &end, 10);
      if (*end != '\0' || index >= node.size())
        throw SceneError("--set " + assignment + ": '" + parts[k] + "' is not an index of the list");
      node.reset(node[index]);
    } else if (node.IsMap() && node[parts[k]].IsDefined()) {
      node.reset(node[parts[k]]);
    } else {
      throw SceneError("--set " + assignment + ": the scene has no '" + parts[k] + "' to set a key in");
    }
  }
  if (node.IsSequence()) {
    char* end = nullptr;
    const unsigned long index = std::strtoul(parts.back().c_str(), &end, 10);
    if (*end != '\0' || index >= node.size())
      throw SceneError("--set " + assignment + ": '" + parts.back() + "' is not an index of the list");
    node[index] = value;
  } else {
    node[parts.back()] = value;
  }
  return key;
}

// Parameters are evaluated in order; each may use the ones above it.
void read_parameters(const YAML::Node& root, SceneSource& source) {
  const YAML::Node parameters = root["parameters"];
  if (!parameters.IsDefined() || parameters.IsNull()) return;
  for (const auto& entry : parameters) {
    const std::string name = entry.first.Scalar();
    const SceneSection section(parameters, "parameters", std::make_shared<const SceneSource>(source));
    source.parameters[name] = section.number(name);
  }
}

Rectangle read_rectangle(const SceneSection& s, const std::string& key) {
  const std::vector<double> v = s.numbers(key, 4);
  const Rectangle r{v[0], v[1], v[2], v[3]};
  if (!(r.x1 > r.x0 && r.y1 > r.y0)) s.fail(key, "expected [x0, y0, x1, y1] with x1 > x0 and y1 > y0");
  return r;
}

void require(bool ok, const SceneSection& s, const std::string& key, const std::string& what) {
  if (!ok) s.fail(key, what);
}

bool contains(const Rectangle& outer, const Rectangle& inner) {
  const double eps = 1e-12 * std::max(outer.width(), outer.height());
  return inner.x0 >= outer.x0 - eps && inner.x1 <= outer.x1 + eps && inner.y0 >= outer.y0 - eps &&
         inner.y1 <= outer.y1 + eps;
}

}  // namespace

Scene parse_scene(const std::string& yaml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides) {
  YAML::Node root = load_yaml(yaml_text, source_name);
  SceneSource source{source_name, {}, {}};
  for (const std::string& o : overrides) source.overridden.insert(apply_override(root, o));
  read_parameters(root, source);
  const auto shared = std::make_shared<const SceneSource>(source);
  const SceneSection top(root, "", shared);
  top.section("parameters");  // read above; marked as known

  Scene scene;
  scene.source = source_name;
  scene.name = top.word("name", "unnamed");
  scene.description = top.word("description", "");

  scene.dp = top.number("dp");
  require(scene.dp > 0.0, top, "dp", "particle spacing must be > 0, got " + std::to_string(scene.dp));

  // Kernel and smoothing length. "auto" gives every kernel the same support radius, 2.6 dp (LIQ's
  // h is its support; the others reach 2h or 3h).
  SolverOptions& o = scene.solver;
  const std::string kernel = top.choice("kernel", {"gaussian", "cubic", "wendland", "liq"}, "gaussian");
  const double x_s = top.number("liq_x_s", 0.3);
  require(x_s > 0.0 && x_s < 1.0, top, "liq_x_s", "must lie in (0, 1)");
  o.kernel = make_kernel(kernel, x_s);
  const bool auto_h = top.has("h_over_dp") && top.word("h_over_dp", "") == "auto";
  scene.h_over_dp = auto_h || !top.has("h_over_dp") ? (kernel == "liq" ? 2.6 : 1.3) : top.number("h_over_dp");
  require(scene.h_over_dp > 0.0, top, "h_over_dp", "must be > 0");

  o.integrator = parse_integrator(top.choice("integrator", {"verlet", "leapfrog"}, "verlet"));
  o.density = parse_density_form(top.choice("density", {"continuity", "summation"}, "continuity"));
  o.neighbour_backend =
      parse_neighbour_backend(top.choice("neighbour_search", {"linked_cells", "quadtree", "brute_force"}, "linked_cells"));

  o.eos.rho0 = top.number("rho0", 1000.0);
  require(o.eos.rho0 > 0.0, top, "rho0", "reference density must be > 0");
  o.eos.c0 = top.number("c0");
  require(o.eos.c0 > 0.0, top, "c0", "speed of sound must be > 0, got " + std::to_string(o.eos.c0));
  o.eos.gamma = top.number("gamma", 7.0);
  require(o.eos.gamma >= 1.0 && o.eos.gamma <= 7.0, top, "gamma", "the Tait exponent must lie in [1, 7]");
  o.mu = top.number("viscosity", 1.0e-3);
  require(o.mu >= 0.0, top, "viscosity", "dynamic viscosity must be >= 0");
  o.artificial_viscosity = top.number("artificial_viscosity", 0.0);
  require(o.artificial_viscosity >= 0.0, top, "artificial_viscosity", "alpha must be >= 0");
  const std::vector<double> g = top.has("gravity") ? top.numbers("gravity", 2) : std::vector<double>{0.0, -9.81};
  o.gravity_x = g[0];
  o.gravity_y = g[1];

  const std::string stepping = top.choice("time_step", {"adaptive", "fixed"}, "adaptive");
  o.time_step.adaptive = stepping == "adaptive";
  o.time_step.cfl = top.number("cfl", 0.2);
  require(o.time_step.cfl > 0.0 && o.time_step.cfl <= 1.0, top, "cfl", "must lie in (0, 1]");
  o.time_step.fixed_dt = top.number("dt", 0.0);
  if (!o.time_step.adaptive) require(o.time_step.fixed_dt > 0.0, top, "dt", "a fixed time step needs dt > 0");
  o.sort_interval = top.integer("sort_interval", 20);
  require(o.sort_interval >= 0, top, "sort_interval", "must be >= 0 (0: never re-sort)");

  scene.end_time = top.number("end_time", 1.0);
  require(scene.end_time >= 0.0, top, "end_time", "must be >= 0, got " + std::to_string(scene.end_time));
  scene.output.interval = top.number("output_interval", 0.01);
  require(scene.output.interval > 0.0, top, "output_interval", "must be > 0");
  scene.output.vtk = top.choice("vtk", {"on", "off"}, "on") == "on";
  // Pictures after end_time are never reached (a shortened run with --set end_time) and dropped.
  for (double t : top.number_list("pictures")) {
    require(t >= 0.0, top, "pictures", "picture times must be >= 0");
    if (t <= scene.end_time) scene.output.picture_times.push_back(t);
  }
  scene.output.picture_field = top.word("picture_field", "pressure");

  for (const SceneSection& f : top.sections("fluid")) {
    FluidRegion region;
    region.name = f.path();
    region.shape = read_rectangle(f, "rectangle");
    require(region.shape.width() >= scene.dp && region.shape.height() >= scene.dp, f, "rectangle",
            "region is smaller than one particle spacing dp: it would hold no particles");
    region.pressure = f.choice("pressure", {"hydrostatic", "zero"}, "hydrostatic") == "hydrostatic"
                          ? InitialPressure::hydrostatic
                          : InitialPressure::zero;
    const std::vector<double> v = f.has("velocity") ? f.numbers("velocity", 2) : std::vector<double>{0.0, 0.0};
    region.vx = v[0];
    region.vy = v[1];
    f.finish();
    scene.fluids.push_back(region);
  }
  if (scene.fluids.empty()) top.fail("fluid", "a scene needs at least one fluid region");

  for (const SceneSection& w : top.sections("walls")) {
    TankWall wall;
    wall.name = w.path();
    wall.interior = read_rectangle(w, "tank");
    wall.layers = w.integer("layers", 3);
    require(wall.layers >= 1, w, "layers", "a wall needs at least one layer of particles");
    wall.closed_top = w.choice("top", {"open", "closed"}, "open") == "closed";
    w.finish();
    for (const FluidRegion& f : scene.fluids)
      if (!contains(wall.interior, f.shape))
        w.fail("tank", f.name + " does not fit inside this tank's interior (the column is larger than the tank)");
    scene.walls.push_back(wall);
  }

  // Domain: the walls' outer box (upwards unbounded above an open top), or given explicitly.
  if (top.has("domain")) {
    const Rectangle d = read_rectangle(top, "domain");
    o.domain = {d.x0, d.x1, d.y0, d.y1};
  } else if (!scene.walls.empty()) {
    Domain d{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const TankWall& w : scene.walls) {
      const double t = w.layers * scene.dp;
      d.x_min = std::min(d.x_min, w.interior.x0 - t);
      d.x_max = std::max(d.x_max, w.interior.x1 + t);
      d.y_min = std::min(d.y_min, w.interior.y0 - t);
      d.y_max = std::max(d.y_max, w.closed_top ? w.interior.y1 + t : std::numeric_limits<double>::infinity());
    }
    o.domain = d;
  }

  if (top.choice("analysis", {"none", "dam_break"}, "none") == "dam_break") {
    const Rectangle& column = scene.fluids.front().shape;
    scene.dam_break = DamBreakAnalysis{column.width(), column.height(), column.x0, column.y0};
  }
  top.finish();
  return scene;
}

}  // namespace sph
