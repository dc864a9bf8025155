// parse_scene: YAML text + --set overrides -> a checked Scene. The schema is the order of the reads
// below; docs/guide/scenes.md describes it for users.
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "sph/diagnostics/flow_measures.hpp"
#include "sph/io/file_output.hpp"
#include "sph/io/names.hpp"
#include "sph/scene/scene.hpp"
#include "sph/scene/scene_reader.hpp"
#include "sph/scene/size_estimate.hpp"

namespace sph {

namespace {

// YAML keeps a key written twice in one mapping and yaml-cpp reads the first; we refuse it, so
// that no value of the file is silently ignored.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& path, const std::string& source_name) {
  if (node.IsSequence()) {
    for (std::size_t k = 0; k < node.size(); ++k) refuse_duplicate_keys(node[k], path + std::to_string(k) + ".", source_name);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> lines;
  for (const auto& item : node) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : "";
    const int line = item.first.Mark().line + 1;
    if (const auto [it, fresh] = lines.emplace(key, line); !fresh)
      throw SceneError(source_name + ":" + std::to_string(line) + ": '" + path + key + "' is given twice (first on line " +
                       std::to_string(it->second) + ")");
    refuse_duplicate_keys(item.second, path + key + ".", source_name);
  }
}

// yaml-cpp reports an unclosed '[' or '{' where it gave up looking for the close, often lines
// later: name the line that opened it (the last bracket still open there, outside quotes and
// comments).
std::string unclosed_bracket(const std::string& text, int error_line) {
  std::vector<std::pair<char, int>> open;
  int line = 1;
  char quote = 0;
  for (std::size_t k = 0; k < text.size() && line <= error_line; ++k) {
    const char c = text[k];
    if (c == '\n') {
      ++line;
      quote = 0;
    } else if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      while (k + 1 < text.size() && text[k + 1] != '\n') ++k;
    } else if (c == '[' || c == '{') {
      open.emplace_back(c, line);
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
    }
  }
  if (open.empty()) return "";
  return std::string(" (the '") + open.back().first + "' on line " + std::to_string(open.back().second) + " is not closed)";
}

// Text from the file, for a message: bytes that are not printable ASCII as \xHH (binary garbage
// must not garble the terminal).
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    }
  }
  return out;
}

YAML::Node load_yaml(const std::string& text, const std::string& source_name) {
  YAML::Node root;
  try {
    refuse_alias_bombs(text, source_name);
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + printable(e.msg) + unclosed_bracket(text, e.mark.line + 1));
  }
  if (!root.IsMap())
    throw SceneError(source_name + ":1: a scene is a mapping of keys (name:, dp:, fluid:, ...), got " +
                     (root.IsNull() ? std::string("nothing") : root.IsScalar() ? "the text '" + printable(root.Scalar().substr(0, 40)) + "'" : "a list"));
  refuse_duplicate_keys(root, "", source_name);
  return root;
}

// Applies one --set key=value to the document; returns the dotted key it set.
std::string apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set " + assignment + ": expected key=value (for example --set kernel=cubic)");
  std::string key = assignment.substr(0, eq);
  if (assignment.find_first_not_of(" \t", eq + 1) == std::string::npos)
    throw SceneError("--set " + assignment + ": no value after '=' (to keep the scene's value, leave the --set out)");
  YAML::Node value;
  try {
    refuse_alias_bombs(assignment.substr(eq + 1), "--set " + assignment);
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
    } else if (node.IsMap()) {
      // A missing mapping, or a method switched `on`, is created: --set shifting.A=3 switches
      // shifting on with A = 3. A misspelt key is still refused, as unknown, by the schema.
      const YAML::Node child = node[parts[k]];
      if (!child.IsDefined() || child.IsNull() || (child.IsScalar() && child.Scalar() == "on"))
        node[parts[k]] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[parts[k]]);
    } else {
      throw SceneError("--set " + assignment + ": '" + parts[k - 1] + "' is not a mapping to set a key in");
    }
  }
  if (!node.IsMap() && !node.IsSequence())
    throw SceneError("--set " + assignment + ": '" + parts[parts.size() - 2] + "' is not a mapping to set a key in");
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
  if (!parameters.IsMap())  // a list of them, say: its entries have no names to iterate
    SceneSection(root, "", std::make_shared<const SceneSource>(source))
        .fail("parameters", "expected a mapping of names to values, such as 'L: 0.146'");
  for (const auto& entry : parameters) {
    const std::string name = entry.first.Scalar();
    const SceneSection section(parameters, "parameters", std::make_shared<const SceneSource>(source));
    source.parameters[name] = section.number(name);
    if (entry.second.IsScalar()) source.parameter_text[name] = entry.second.Scalar();
  }
}

// A rule a key's value must meet: refused naming the key when broken, and listed by sph keys.
void require(bool ok, const SceneSection& s, const std::string& key, const std::string& what) {
  s.rule(key, what);
  if (!ok) s.fail(key, what);
}

Rectangle read_rectangle(const SceneSection& s, const std::string& key) {
  const std::vector<double> v = s.numbers(key, 4);
  const Rectangle r{v[0], v[1], v[2], v[3]};
  require(r.x1 > r.x0 && r.y1 > r.y0, s, key, "expected [x0, y0, x1, y1] with x1 > x0 and y1 > y0");
  return r;
}

// Exactly one of rectangle / circle / ellipse / polygon.
Shape read_shape(const SceneSection& s) {
  std::vector<Shape> shapes;
  std::string key;
  if (s.has("rectangle")) shapes.push_back(read_rectangle(s, key = "rectangle"));
  if (s.has("circle")) {
    const SceneSection c = s.section(key = "circle");
    const std::vector<double> centre = c.numbers("centre", 2);
    shapes.push_back(Circle{{centre[0], centre[1]}, c.number("radius")});
    c.finish();
  }
  if (s.has("ellipse")) {
    const SceneSection e = s.section(key = "ellipse");
    const std::vector<double> centre = e.numbers("centre", 2), axes = e.numbers("axes", 2);
    shapes.push_back(Ellipse{{centre[0], centre[1]}, axes[0], axes[1], e.number("angle", 0.0)});
    e.finish();
  }
  if (s.has("polygon")) shapes.push_back(Polygon{s.points(key = "polygon")});
  if (shapes.size() != 1) {
    s.fail(shapes.empty() ? "rectangle" : key, "a region needs exactly one of rectangle, circle, ellipse or polygon");
  }
  const std::string problem = shape_problem(shapes.front());
  if (key != "rectangle")  // read_rectangle states its own
    s.rule(key, key == "circle" ? "radius > 0" : key == "ellipse" ? "both axes > 0" : "at least 3 distinct vertices, no edges that cross");
  if (!problem.empty()) s.fail(key, problem);
  return shapes.front();
}

bool inside_box(const Rectangle& box, const Rectangle& r) {
  const double eps = 1e-9 * std::max(box.width(), box.height());
  return r.x0 >= box.x0 - eps && r.x1 <= box.x1 + eps && r.y0 >= box.y0 - eps && r.y1 <= box.y1 + eps;
}

// The outer box of the wall particles, for the domain and the periodic checks.
Rectangle wall_extent(const Wall& w, double dp) {
  if (const auto* tank = std::get_if<TankWalls>(&w.shape)) {
    const double t = w.layers * dp;
    const Rectangle& r = tank->interior;
    return {r.x0 - t, r.y0 - t, r.x1 + t, tank->closed_top ? r.y1 + t : r.y1};
  }
  return bounding_box(*wall_solid(w, dp));
}

FluidRegion read_fluid(const SceneSection& f) {
  FluidRegion region;
  region.name = f.has("name") ? f.word("name", "") : f.path();
  region.shape = read_shape(f);
  for (const SceneSection& hole : f.sections("except")) {
    region.except.push_back(read_shape(hole));
    hole.finish();
  }
  region.lattice = f.choice("lattice", {"square", "hexagonal"}, "square") == "square" ? Lattice::square : Lattice::hexagonal;
  std::tie(region.vx, region.vy) = f.expression_pair("velocity", {"x", "y"}, "0");
  region.jitter = f.number("jitter", 0.0);
  require(region.jitter >= 0.0 && region.jitter < 0.5, f, "jitter", "must lie in [0, 0.5) (in units of dp)");
  // pressure: hydrostatic (below a free surface at `surface`, default the region's top), zero, or
  // any expression of x and y.
  const std::string pressure = f.word("pressure", "hydrostatic");
  if (pressure == "hydrostatic") {
    region.pressure = InitialPressure::hydrostatic;
    region.surface_y = f.number("surface", bounding_box(region.shape).y1);
  } else if (pressure == "zero") {
    region.pressure = InitialPressure::zero;
  } else {
    region.pressure = InitialPressure::field;
    region.pressure_field = f.expression("pressure", {"x", "y"}, "0");
  }
  f.finish();
  return region;
}

Wall read_wall(const SceneSection& w, double dp) {
  Wall wall;
  wall.name = w.has("name") ? w.word("name", "") : w.path();
  const int kinds = w.has("tank") + w.has("segment") + w.has("plate");
  if (kinds != 1) w.fail(w.has("tank") ? "tank" : "segment", "a wall needs exactly one of tank, segment or plate");
  if (w.has("tank")) {
    TankWalls tank{read_rectangle(w, "tank"), w.choice("top", {"open", "closed"}, "open") == "closed"};
    wall.shape = tank;
  } else if (w.has("segment")) {
    const std::vector<Point> ends = w.points("segment");
    if (ends.size() != 2) w.fail("segment", "expected two points [[x0, y0], [x1, y1]]");
    if (std::hypot(ends[1].x - ends[0].x, ends[1].y - ends[0].y) < dp)
      w.fail("segment", "the segment is shorter than the particle spacing dp");
    wall.shape = SegmentWall{ends[0], ends[1]};
  } else {
    const Rectangle plate = read_rectangle(w, "plate");
    require(plate.width() >= dp && plate.height() >= dp, w, "plate", "a plate must be at least dp thick");
    wall.shape = Plate{plate};
  }
  wall.layers = w.integer("layers", 3);
  require(wall.layers >= 1 && wall.layers <= 20, w, "layers",
          "must be 1 to 20 (a wall needs one layer of particles; the kernel reaches at most 4 spacings)");
  if (w.has("velocity")) wall.velocity = w.expression_pair("velocity", {"t"}, "0");
  w.finish();
  return wall;
}

// The tank-drain analysis: its drain is `drain: NAME`, an outflow layer with a velocity or an
// open boundary's outlet; by default the first such layer, else the first outlet zone.
TankDrainAnalysis read_tank_drain(const SceneSection& a, const Scene& scene, bool detailed) {
  const char* needs = "the tank-drain analysis needs `intake: [x0, y0, x1, y1]` (the region gas reaching it has broken "
                      "through) and a drain: an outlet with a velocity or an open boundary's outlet";
  if (!detailed) a.fail("analysis", needs);
  const std::string name = a.has("drain") ? a.word("drain", "") : "";
  const auto named = [&](const std::string& n) { return name.empty() || n == name; };
  const auto layer = std::find_if(scene.outlets.begin(), scene.outlets.end(),
                                  [&](const Outlet& o) { return o.velocity && named(o.name); });
  const auto zone = std::find_if(scene.openings.begin(), scene.openings.end(),
                                 [&](const Opening& o) { return o.kind == OpeningKind::outlet && named(o.name); });
  if (layer == scene.outlets.end() && zone == scene.openings.end()) {
    if (name.empty()) a.fail("type", needs);
    a.fail("drain", "no outlet with a velocity and no open boundary's outlet is named '" + name + "'");
  }
  const Rectangle intake = read_rectangle(a, "intake");
  TankDrainAnalysis tank{intake, a.has("watch") ? read_rectangle(a, "watch") : intake, std::nullopt, {}, std::nullopt, {}, 0.0};
  const double rho0 = scene.solver.eos.rho0;
  constexpr double settling = 0.05;  // [s] of start-up after the ramp before the rate is measured
  if (layer != scene.outlets.end()) {
    const auto [vx, vy] = *layer->velocity;
    // The section across the velocity: the region's width for a vertical drain, its height for a horizontal one.
    const double section = std::abs(vy) >= std::abs(vx) ? layer->region.width() : layer->region.height();
    tank.expected_rate = [rate = rho0 * std::hypot(vx, vy) * section](double) { return rate; };
    tank.rate_from = layer->ramp + settling;
  } else {
    const Rectangle& r = zone->region;
    const int axis = zone->flow.axis;
    const double dp = scene.dp;
    const double inner = axis == 0 ? (zone->flow.sign > 0 ? r.x0 : r.x1) : (zone->flow.sign > 0 ? r.y0 : r.y1);
    const double band = -2.0 * dp * zone->flow.sign;  // into the fluid
    tank.face_band = axis == 0 ? Rectangle{std::min(inner, inner + band), r.y0, std::max(inner, inner + band), r.y1}
                               : Rectangle{r.x0, std::min(inner, inner + band), r.x1, std::max(inner, inner + band)};
    if (zone->velocity) {
      // The prescribed velocity's component along the flow, averaged over the inner face.
      tank.expected_rate = [rho0, velocity = *zone->velocity, r, axis, inner, sign = zone->flow.sign](double t) {
        constexpr int points = 32;
        double sum = 0.0;
        for (int k = 0; k < points; ++k) {
          const double s = (k + 0.5) / points;
          const double x = axis == 0 ? inner : r.x0 + s * r.width(), y = axis == 0 ? r.y0 + s * r.height() : inner;
          sum += sign * (axis == 0 ? velocity.first({x, y, t}) : velocity.second({x, y, t}));
        }
        return rho0 * sum / points * (axis == 0 ? r.height() : r.width());
      };
    }
    tank.rate_from = settling;
  }
  if (a.has("rate_from")) {
    tank.rate_from = a.number("rate_from");
    require(tank.rate_from >= 0.0, a, "rate_from", "must be >= 0 [s]");
  }
  if (a.has("pictures_after_breakthrough")) {
    tank.pictures_after_breakthrough = a.number_list("pictures_after_breakthrough");
    for (double t : tank.pictures_after_breakthrough)
      require(t >= 0.0 && t < max_picture_time, a, "pictures_after_breakthrough", "times after the breakthrough must lie in [0, 1e9) s");
  }
  if (a.has("after_breakthrough")) {
    tank.after_breakthrough = a.number("after_breakthrough");
    require(*tank.after_breakthrough >= 0.0, a, "after_breakthrough", "must be >= 0 [s]");
  }
  return tank;
}

// analysis: a name, or a mapping {type: name, ...parameters}.
Analysis read_analysis(const SceneSection& top, const Scene& scene) {
  const bool detailed = top.has_mapping("analysis");
  std::optional<SceneSection> details;
  if (detailed) details.emplace(top.section("analysis"));
  const SceneSection& a = detailed ? *details : top;
  // A parameter of the analysis: from its mapping, or the default when it is named by a word (not
  // read from the top level, where the key would be accepted as known).
  const auto parameter = [&](const char* name, double fallback) { return detailed ? a.number(name, fallback) : fallback; };
  const auto positive_parameter = [&](const char* name, double fallback) {
    const double value = parameter(name, fallback);
    if (detailed) require(value > 0.0, a, name, "must be > 0");
    return value;
  };
  const std::string key = detailed ? "type" : "analysis";
  const std::string type =
      a.choice(key, {"none", "dam_break", "taylor_green", "hydrostatic", "poiseuille", "couette", "elliptical_drop", "tank_drain"}, "none");
  const FluidRegion& first = scene.fluids.front();
  const Rectangle column = bounding_box(first.shape);
  const Domain& d = scene.solver.domain;
  Analysis analysis;
  if (type == "dam_break") {
    if (!std::holds_alternative<Rectangle>(first.shape) || scene.walls.empty() ||
        !std::holds_alternative<TankWalls>(scene.walls.front().shape))
      a.fail(key, "the dam-break analysis needs a rectangular column as fluid.0 and a tank as walls.0");
    analysis = DamBreakAnalysis{column.width(), column.height(), column.x0, column.y0};
  } else if (type == "taylor_green") {
    if (!d.periodic_x || !d.periodic_y || std::abs((d.x_max - d.x_min) - (d.y_max - d.y_min)) > 1e-12)
      a.fail(key, "the Taylor-Green analysis needs a square domain periodic in x and y");
    analysis = TaylorGreenAnalysis{positive_parameter("U", 1.0), d.x_max - d.x_min};
  } else if (type == "hydrostatic") {
    if (first.pressure != InitialPressure::hydrostatic) a.fail(key, "the hydrostatic analysis needs a hydrostatic fluid.0");
    analysis = HydrostaticAnalysis{first.surface_y};
  } else if (type == "poiseuille") {
    if (!d.periodic_x) a.fail(key, "the Poiseuille analysis needs a domain periodic in x");
    analysis = PoiseuilleAnalysis{parameter("y0", column.y0), parameter("y1", column.y1)};
  } else if (type == "couette") {
    if (!d.periodic_x || !detailed) a.fail(key, "the Couette analysis needs a domain periodic in x and `U:`, the moving wall's speed");
    analysis = CouetteAnalysis{parameter("y0", column.y0), parameter("y1", column.y1), positive_parameter("U", 1.0)};
  } else if (type == "elliptical_drop") {
    if (!std::holds_alternative<Circle>(first.shape) || !scene.walls.empty() || !detailed)
      a.fail(key, "the elliptical-drop analysis needs a circle as fluid.0, no walls, and `A0:`, its initial strain rate");
    analysis = EllipticalDropAnalysis{positive_parameter("A0", 1.0)};
  } else if (type == "tank_drain") {
    analysis = read_tank_drain(a, scene, detailed);
  }
  if (detailed) a.finish();
  return analysis;
}

// A whole number, or a number, no smaller than `lowest`: the key's stated rule.
int whole_at_least(const SceneSection& s, const std::string& key, int fallback, int lowest) {
  const int n = s.integer(key, fallback);
  require(n >= lowest, s, key, "must be a whole number >= " + std::to_string(lowest));
  return n;
}
double at_least(const SceneSection& s, const std::string& key, double fallback, double lowest) {
  const double v = s.number(key, fallback);
  require(v >= lowest, s, key, "must be >= " + io::format_double(lowest) + ", got " + io::format_double(v));
  return v;
}

// The paper's stability methods and the modern ones (docs/guide/scenes.md lists every key), a
// reader each. Each is off unless the scene switches it on; `on` takes the defaults.

std::optional<ArtificialPressureOptions> read_artificial_pressure(const SceneSection& top) {
  const auto ap = top.switchable_section("artificial_pressure");
  if (!ap) return std::nullopt;
  ArtificialPressureOptions a;
  a.eps = at_least(*ap, "eps", a.eps, 0.0);
  a.eps_positive = at_least(*ap, "eps_positive", a.eps_positive, 0.0);
  a.n = whole_at_least(*ap, "n", a.n, 1);
  ap->finish();
  return a;
}

// (22): its cut-off, in the pair's spacing, lies inside the kernel's reach `support` (in dp),
// where the neighbour search finds the pairs; v_max is a tenth of c0 unless given.
std::optional<RepulsionOptions> read_repulsion(const SceneSection& top, double c0, double support) {
  const auto lj = top.switchable_section("repulsion");
  if (!lj) return std::nullopt;
  RepulsionOptions r;
  if (!lj->has("beta")) lj->fail("beta", "is required: the strength beta of (22), a force beta v_max^2 (Monaghan 1994 uses 5 g H for beta v_max^2)");
  r.beta = at_least(*lj, "beta", 0.0, 0.0);
  r.v_max = lj->number("v_max", c0 / 10.0);
  require(r.v_max > 0.0, *lj, "v_max", "must be > 0");
  r.r0_over_dp = lj->number("r0", 1.0);
  require(r.r0_over_dp > 0.0 && r.r0_over_dp < support, *lj, "r0",
          "the cut-off (in units of the pair's spacing) must lie in (0, the kernel's reach in spacings), where the "
          "neighbour search finds the pairs; here " + io::format_double(support));
  r.n1 = whole_at_least(*lj, "n1", 12, 1);
  r.n2 = whole_at_least(*lj, "n2", 6, 1);
  require(r.n1 > r.n2, *lj, "n1", "must be larger than n2, so that the force repels inside r0");
  r.fluid_pairs = lj->choice("pairs", {"boundary", "all"}, "boundary") == "all";
  lj->finish();
  return r;
}

// smoothing_length: a form, or a mapping with the form and its parameters. (25)'s K is by default
// the one that gives fluid.0 its h at rest (h_over_dp on fluid.0's lattice).
SmoothingLengthOptions read_smoothing_length(const SceneSection& top, const Scene& scene) {
  SmoothingLengthOptions h;
  const std::string key = "smoothing_length";
  const double K = scene.h_over_dp / std::sqrt(lattice_cell_area(1.0, scene.fluids.front().lattice));
  if (!top.has_mapping(key)) {
    h.form = parse_smoothing_length_form(top.choice(key, {"fixed", "density", "mass", "rate", "akde"}, "fixed"));
    h.K = K;
    return h;
  }
  const SceneSection hs = top.section(key);
  h.form = parse_smoothing_length_form(hs.choice("form", {"fixed", "density", "mass", "rate", "akde"}, "fixed"));
  h.K = hs.number("K", K);
  require(h.K > 0.0, hs, "K", "must be > 0");
  h.k = hs.number("k", 1.0);
  require(h.k > 0.0, hs, "k", "must be > 0");
  h.eps = hs.number("eps", 0.5);
  require(h.eps >= 0.0 && h.eps <= 1.0, hs, "eps", "must lie in [0, 1]");
  hs.finish();
  return h;
}

std::optional<DensityDiffusionOptions> read_density_diffusion(const SceneSection& top) {
  const auto dd = top.switchable_section("density_diffusion");
  if (!dd) return std::nullopt;
  DensityDiffusionOptions d;
  d.form = dd->choice("form", {"molteni", "fourtakas"}, "fourtakas") == "molteni" ? DensityDiffusionForm::molteni
                                                                                 : DensityDiffusionForm::fourtakas;
  d.delta = at_least(*dd, "delta", d.delta, 0.0);
  dd->finish();
  return d;
}

std::optional<ShiftingOptions> read_shifting(const SceneSection& top) {
  const auto sh = top.switchable_section("shifting");
  if (!sh) return std::nullopt;
  ShiftingOptions s;
  s.A = at_least(*sh, "A", s.A, 0.0);
  s.R = at_least(*sh, "R", s.R, 0.0);
  s.n = whole_at_least(*sh, "n", s.n, 1);
  s.max_shift = sh->number("max_shift", s.max_shift);
  require(s.max_shift > 0.0 && s.max_shift <= 0.5, *sh, "max_shift", "must lie in (0, 0.5] (in units of the spacing)");
  sh->finish();
  return s;
}

// A graded h across a zone's edge needs an h the band can set: fixed, or the reference that (24)
// and (27) scale. With (25), which sets h from the mass, and (26), which integrates it, h jumps.
std::optional<RefinementOptions> read_refinement(const SceneSection& top, SmoothingLengthForm form) {
  const auto rf = top.switchable_section("refinement");
  if (!rf) return std::nullopt;
  RefinementOptions r;
  for (const SceneSection& zone : rf->sections("zones")) {
    r.zones.push_back(read_shape(zone));
    zone.finish();
  }
  r.near_surface = at_least(*rf, "near_surface", 0.0, 0.0);
  r.near_walls = at_least(*rf, "near_walls", 0.0, 0.0);
  // near: [{outlet: NAME, distance: D}, {wall: NAME, ...}, {opening: NAME, ...}]; the regions are
  // found once the walls, outlets and open boundaries are read (resolve_near_regions).
  for (const SceneSection& n : rf->sections("near")) {
    const int given = n.has("outlet") + n.has("wall") + n.has("opening");
    if (given != 1) n.fail("outlet", "a region to refine near is one outlet: NAME, wall: NAME or opening: NAME");
    const std::string key = n.has("outlet") ? "outlet" : n.has("wall") ? "wall" : "opening";
    NearRegion region{key + ":" + n.word(key, ""), Rectangle{}, n.number("distance")};
    require(region.distance > 0.0, n, "distance", "must be > 0 [m]");
    n.finish();
    r.near.push_back(region);
  }
  r.hysteresis = at_least(*rf, "hysteresis", r.hysteresis, 0.0);
  r.min_neighbours = whole_at_least(*rf, "min_neighbours", 0, 0);
  r.velocity_gradient = at_least(*rf, "velocity_gradient", 0.0, 0.0);
  if (r.zones.empty() && r.near_surface == 0.0 && r.near_walls == 0.0 && r.near.empty() && r.min_neighbours == 0 &&
      r.velocity_gradient == 0.0)
    rf->fail("zones", "refinement needs a criterion: zones, near_surface, near_walls, near, min_neighbours or velocity_gradient");
  r.max_level = whole_at_least(*rf, "max_level", 1, 1);
  require(r.max_level <= 8, *rf, "max_level", "must be at most 8 (each level has 4 times the particles)");
  r.eta = rf->number("eta", r.eta);
  require(r.eta > 0.0 && r.eta < 1.0, *rf, "eta", "must lie in (0, 1)");
  r.alpha = rf->number("alpha", r.alpha);
  require(r.alpha > 0.0 && r.alpha < 1.0, *rf, "alpha", "must lie in (0, 1)");
  r.merge = rf->choice("merge", {"off", "on"}, "off") == "on";
  const bool gradable = form != SmoothingLengthForm::mass && form != SmoothingLengthForm::rate;
  r.transition = rf->number("transition", gradable ? default_transition : 0.0);
  require(r.transition == 0.0 || (r.transition >= 1.0 && r.transition <= 20.0), *rf, "transition",
          "must be 0 (h jumps at a split) or 1 to 20 spacings of the coarser particles");
  if (r.transition > 0.0 && !gradable)
    rf->fail("transition", std::string("grades h, but smoothing_length: ") +
                               (form == SmoothingLengthForm::mass ? "mass sets h from the mass (25)" : "rate integrates h (26)") +
                               ": leave transition out (h then jumps at a split) or choose another smoothing_length");
  rf->finish();
  return r;
}

// The Shepard filter's interval in steps; 0: off.
int read_shepard_filter(const SceneSection& top) {
  const auto sf = top.switchable_section("shepard_filter");
  if (!sf) return 0;
  const int interval = whole_at_least(*sf, "interval", 30, 1);
  sf->finish();
  return interval;
}

// The start's drag on the fluid; off unless given.
std::optional<StartDamping> read_start_damping(const SceneSection& top) {
  const auto d = top.switchable_section("start_damping");
  if (!d) return std::nullopt;
  StartDamping damping{d->number("until"), d->number("time_scale")};
  require(damping.until > 0.0, *d, "until", "the time the drag ends [s] must be > 0");
  require(damping.time_scale > 0.0, *d, "time_scale", "the drag's e-folding time [s] must be > 0");
  d->finish();
  return damping;
}

void read_stability_methods(const SceneSection& top, Scene& scene) {
  SolverOptions& o = scene.solver;
  o.artificial_pressure = read_artificial_pressure(top);
  o.repulsion = read_repulsion(top, o.eos.c0, kernel_support(o.kernel) * scene.h_over_dp);
  o.smoothing_length = read_smoothing_length(top, scene);
  o.density_diffusion = read_density_diffusion(top);
  o.shifting = read_shifting(top);
  o.refinement = read_refinement(top, o.smoothing_length.form);
  o.shepard_interval = read_shepard_filter(top);
  o.start_damping = read_start_damping(top);
  if (o.refinement) {  // the band grades from the unsplit h the field a form scales, or h itself
    o.refinement->unsplit_h = scene.h_over_dp * scene.dp;
    o.refinement->h_over_dp = scene.h_over_dp;
    const SmoothingLengthForm form = o.smoothing_length.form;
    o.refinement->grades_reference = form == SmoothingLengthForm::density || form == SmoothingLengthForm::akde;
  }
}

// The limits that judge a run (stability_criteria.hpp): a mapping, every key optional.
void read_stability_criteria(const SceneSection& top, Scene& scene) {
  if (!top.has("stability")) return;
  if (!top.has_mapping("stability")) top.fail("stability", "expected a mapping of limits (docs/guide/scenes.md#stability-limits)");
  const SceneSection st = top.section("stability");
  StabilityCriteria& c = scene.stability;
  c.stop_when_unstable = st.choice("on_unstable", {"continue", "stop"}, "continue") == "stop";
  auto positive = [&](const char* key, double fallback) {
    const double v = st.number(key, fallback);
    if (!(v > 0.0)) st.fail(key, "must be > 0");
    return v;
  };
  for (const FlowMeasure& m : flow_measures()) {  // each measure's limit, by the key the table gives it
    if (!m.limit) continue;
    const std::string key(m.limit_key);
    if (m.whole) {  // a count: none, or some
      const int count = st.integer(key, static_cast<int>(c.*m.limit));
      require(count >= 0, st, key, "must be >= 0");
      c.*m.limit = count;
    } else {
      c.*m.limit = positive(key.c_str(), c.*m.limit);
    }
  }
  c.clump_distance = positive("clump_distance", c.clump_distance);
  require(c.clump_distance < 1.0, st, "clump_distance", "must be < 1 (a fraction of the pair's spacing)");
  c.void_gap = st.number("void_gap", c.void_gap);
  require(c.void_gap > 1.5, st, "void_gap", "must be > 1.5 spacings (a square lattice has empty discs of 1.41)");
  c.warn_mean_density_error = positive("warn_mean_density_error", c.warn_mean_density_error);
  st.finish();
}

double gap_between(const Rectangle& a, const Rectangle& b) {
  const double dx = std::max({0.0, a.x0 - b.x1, b.x0 - a.x1}), dy = std::max({0.0, a.y0 - b.y1, b.y0 - a.y1});
  return std::hypot(dx, dy);
}

// Whether any of the points lies in the wall: outside a tank's interior, inside another wall's solid.
bool in_wall(const Wall& w, const std::vector<Point>& points, double dp) {
  if (const auto* tank = std::get_if<TankWalls>(&w.shape))
    return std::any_of(points.begin(), points.end(), [&](Point p) { return !contains(tank->interior, p); });
  const Shape solid = *wall_solid(w, dp);
  return std::any_of(points.begin(), points.end(), [&](Point p) { return contains(solid, p); });
}

// A plate may not overlap another wall nor close an outlet; an outflow layer may not lie in a
// wall, and its velocity must carry the fluid away (out of the region's side facing it).
void check_plates_and_outlets(const SceneSection& top, const Scene& scene) {
  const double dp = scene.dp;
  const auto walls = top.sections("walls");
  const auto outlets = top.sections("outlets");
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const auto* plate = std::get_if<Plate>(&scene.walls[k].shape);
    if (!plate) continue;
    const std::vector<Point> points = fill_rectangle(plate->solid, dp);
    for (std::size_t j = 0; j < scene.walls.size(); ++j)
      if (j != k && in_wall(scene.walls[j], points, dp))
        walls[k].fail("plate", "the plate " + scene.walls[k].name + " overlaps the wall " + scene.walls[j].name);
    for (const Outlet& outlet : scene.outlets)
      if (gap_between(plate->solid, outlet.region) < dp)
        walls[k].fail("plate", "the plate " + scene.walls[k].name + " closes the outlet " + outlet.name +
                                   " (less than dp = " + std::to_string(dp) + " between them)");
  }
  for (std::size_t k = 0; k < scene.outlets.size(); ++k) {
    const Outlet& outlet = scene.outlets[k];
    if (!outlet.velocity) continue;  // a plain sink: only fluid that reaches it matters
    const std::vector<Point> points = fill_rectangle(outlet.region, dp);
    for (const Wall& w : scene.walls)
      if (in_wall(w, points, dp))
        outlets[k].fail("rectangle", "the outflow layer " + outlet.name + " lies (partly) inside the wall " + w.name);
    // The fluid lattice point nearest the outlet's centre: the velocity must point away from it.
    const Point centre{0.5 * (outlet.region.x0 + outlet.region.x1), 0.5 * (outlet.region.y0 + outlet.region.y1)};
    double nearest = std::numeric_limits<double>::infinity();
    Point from = centre;
    for (const FluidRegion& f : scene.fluids)
      for (const Point& p : fill_region(f, dp))
        if (const double d = std::hypot(p.x - centre.x, p.y - centre.y); d < nearest) nearest = d, from = p;
    const auto [vx, vy] = *outlet.velocity;
    if ((centre.x - from.x) * vx + (centre.y - from.y) * vy <= 0.0)
      outlets[k].fail("velocity", "the outflow velocity of " + outlet.name +
                                      " points into the fluid: it must carry the fluid out of the domain");
  }
}

// An open boundary's zone: deep enough along the flow that the fluid at its inner face has a full
// kernel support, at least dp across, inside the domain, clear of walls, fluid regions and the
// other openings.
void check_openings(const SceneSection& top, const Scene& scene) {
  const double dp = scene.dp, reach = kernel_support(scene.solver.kernel) * scene.h_over_dp * dp;
  const auto sections = top.sections("open_boundaries");
  for (std::size_t k = 0; k < scene.openings.size(); ++k) {
    const Opening& o = scene.openings[k];
    const SceneSection& section = sections[k];
    const std::string key(to_string(o.kind));
    const Rectangle& r = o.region;
    const double depth = o.flow.axis == 0 ? r.width() : r.height(), span = o.flow.axis == 0 ? r.height() : r.width();
    if (depth < reach - 1e-12 * reach)
      section.fail(key, "the zone of " + o.name + " is " + std::to_string(depth) + " m deep along the flow: it must be at least a kernel radius (" +
                            std::to_string(reach) + " m) deep, so that the fluid at its face has a full support");
    if (span < dp) section.fail(key, "the zone of " + o.name + " must be at least dp = " + std::to_string(dp) + " across the flow");
    const Domain& d = scene.solver.domain;
    if (!d.contains(r.x0, r.y0) || !d.contains(r.x1, r.y1)) section.fail(key, "the zone of " + o.name + " reaches outside the domain");
    const std::vector<Point> points = fill_rectangle(r, dp);
    for (const Wall& w : scene.walls)
      if (in_wall(w, points, dp)) section.fail(key, "the zone of " + o.name + " lies (partly) inside the wall " + w.name);
    for (const FluidRegion& f : scene.fluids) {
      // The zones are filled on the square lattice (mass rho0 dp^2), and an inlet feeds the fluid
      // with their particles: a hexagonal region's would differ in mass and spacing.
      if (f.lattice == Lattice::hexagonal)
        section.fail(key, "open boundaries fill their zones on the square lattice, and the fluid region " + f.name +
                              " is hexagonal: its particles would differ in mass and spacing from the zones'; use lattice: square");
      for (const Point& p : fill_region(f, dp))
        if (contains(r, p)) section.fail(key, "the zone of " + o.name + " overlaps the fluid region " + f.name + ": the zone fills itself");
    }
    for (std::size_t j = 0; j < k; ++j)
      if (gap_between(r, scene.openings[j].region) < dp)
        section.fail(key, "the zone of " + o.name + " touches that of " + scene.openings[j].name + " (less than dp between them)");
  }
}

// A probe: a name (unique: it heads its column of probes.csv) and one of pressure: [x, y],
// level: x, flow: [[x0, y0], [x1, y1]].
ProbeSpec read_probe(const SceneSection& p, const Scene& scene) {
  ProbeSpec probe;
  if (!p.has("name")) p.fail("name", "a probe needs a name (its column in probes.csv)");
  probe.name = p.word("name", "");
  if (const std::string problem = io::name_problem(probe.name); !problem.empty()) p.fail("name", problem);
  if (probe.name.find(',') != std::string::npos) p.fail("name", "a probe's name heads a column of probes.csv: it holds no comma");
  for (const ProbeSpec& other : scene.probes)
    if (other.name == probe.name) p.fail("name", "two probes are named '" + probe.name + "'");
  const int kinds = int(p.has("pressure")) + int(p.has("vx")) + int(p.has("vy")) + int(p.has("level")) + int(p.has("flow")) +
                    int(p.has("sensor"));
  if (kinds != 1)
    p.fail("name", "a probe is one of pressure: [x, y], vx: [x, y], vy: [x, y], level: x, flow: [[x0, y0], [x1, y1]] or "
                   "sensor: [[x0, y0], [x1, y1]]");
  if (p.has("pressure")) {
    const std::vector<double> at = p.numbers("pressure", 2);
    probe.shape = PressureProbe{{at[0], at[1]}};
  } else if (p.has("vx") || p.has("vy")) {
    const int axis = p.has("vx") ? 0 : 1;
    const std::vector<double> at = p.numbers(axis == 0 ? "vx" : "vy", 2);
    probe.shape = VelocityProbe{{at[0], at[1]}, axis};
  } else if (p.has("level")) {
    probe.shape = LevelProbe{p.number("level")};
  } else {
    const std::string key = p.has("flow") ? "flow" : "sensor";
    const std::vector<Point> ends = p.points(key);
    if (ends.size() != 2 || (ends[0].x == ends[1].x && ends[0].y == ends[1].y))
      p.fail(key, "expected a segment [[x0, y0], [x1, y1]] of two distinct points");
    if (key == "flow") probe.shape = FlowProbe{ends[0], ends[1]};
    else probe.shape = PressureSensor{ends[0], ends[1]};
  }
  p.finish();
  return probe;
}

// The scene's own conditions on its parameters, stated by its author: each must come out > 0.
void read_author_checks(const SceneSection& top) {
  for (const SceneSection& check : top.sections("checks")) {
    const double value = check.number("positive");
    const std::string message = check.word("message", "");
    if (!(value > 0.0)) check.fail("positive", message + ", got " + std::to_string(value));  // the author's rule
    check.finish();
  }
}

void read_name(const SceneSection& top, Scene& scene) {
  scene.name = top.word("name", "unnamed");
  // The name is the default output folder, out/NAME: a plain name, never a path.
  require(!scene.name.empty() && scene.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") ==
                                     std::string::npos && scene.name != "." && scene.name != "..",
          top, "name", "must be a plain name (letters, digits, '_', '-', '.'), not a path: it names the output folder out/NAME");
  scene.description = top.word("description", "");
}

// The spacing and the kernel: h = 1.3 dp by default ("auto"), for every kernel (the compact ones
// reach 2h = 2.6 dp, the Gaussian is cut at 3h).
void read_resolution(const SceneSection& top, Scene& scene) {
  scene.dp = top.number("dp");
  scene.dp_origin = top.derivation("dp");
  require(scene.dp > 0.0, top, "dp", "particle spacing must be > 0, got " + std::to_string(scene.dp));
  const std::string kernel = top.choice("kernel", kernel_names(), Gaussian::name);
  const double x_s = top.number("liq_x_s", 0.3);
  require(x_s > 0.0 && x_s < 1.0, top, "liq_x_s", "must lie in (0, 1)");
  scene.solver.kernel = make_kernel(kernel, x_s);
  scene.h_over_dp = top.says("h_over_dp", "auto") ? 1.3 : top.number("h_over_dp", 1.3);
  require(scene.h_over_dp >= 0.5 && scene.h_over_dp <= 4.0, top, "h_over_dp",
          "must be 0.5 to 4 (h = 1 - 2 dp is usual; beyond 4 a particle has hundreds of neighbours)");
}

// How the solver works: the integrator, the density's form, the search, the pairs' data.
void read_solver_choices(const SceneSection& top, SolverOptions& o) {
  o.integrator = parse_integrator(top.choice("integrator", {"verlet", "leapfrog"}, "verlet"));
  o.density = parse_density_form(top.choice("density", {"continuity", "summation"}, "continuity"));
  o.neighbour_backend =
      parse_neighbour_backend(top.choice("neighbour_search", {"linked_cells", "quadtree", "brute_force"}, "linked_cells"));
  o.neighbour_skin = top.number("neighbour_skin", default_neighbour_skin);
  require(o.neighbour_skin >= 0.0 && o.neighbour_skin <= 1.0, top, "neighbour_skin",
          "must be from 0 (a search every step) to 1 (candidates to twice the cutoff)");
  o.sort_interval = top.integer("sort_interval", 20);
  require(o.sort_interval >= 0, top, "sort_interval", "must be >= 0 (0: never re-sort)");
  // store: faster; recompute: a third less memory in a large run (docs/reports/performance.md).
  o.pair_data = top.choice("pair_data", {"store", "recompute"}, "store") == "store" ? PairData::store : PairData::recompute;
  // How the walls act on the fluid (boundary/walls.hpp).
  o.walls.model = parse_wall_model(top.choice("wall_model", {"dynamic", "adami"}, "dynamic"));
  if (o.walls.model == WallModel::adami)
    o.walls.slip = parse_wall_slip(top.choice("wall_slip", {"no_slip", "free_slip"}, "no_slip"));
  else
    require(!top.has("wall_slip"), top, "wall_slip",
            "only wall_model: adami has a slip condition (the dynamic walls' drag is what their one-sided sums give)");
}

// The fluid: the Tait equation of state (3), its viscosity, gravity.
void read_fluid_properties(const SceneSection& top, SolverOptions& o) {
  o.eos.rho0 = top.number("rho0", 1000.0);
  require(o.eos.rho0 > 0.0, top, "rho0", "reference density must be > 0");
  o.eos.c0 = top.number("c0");
  require(o.eos.c0 > 0.0, top, "c0", "speed of sound must be > 0, got " + std::to_string(o.eos.c0));
  o.eos.gamma = top.number("gamma", 7.0);
  require(o.eos.gamma >= 1.0 && o.eos.gamma <= 7.0, top, "gamma", "the Tait exponent must lie in [1, 7]");
  o.eos.background = top.number("background_pressure", 0.0);
  require(o.eos.background >= 0.0, top, "background_pressure", "must be >= 0 (it keeps a confined flow out of negative pressure)");
  o.mu = top.number("viscosity", 1.0e-3);
  require(o.mu >= 0.0, top, "viscosity", "dynamic viscosity must be >= 0");
  o.viscous_form = parse_viscous_form(top.choice("viscous_form", {"stress", "morris"}, "stress"));
  o.artificial_viscosity = top.number("artificial_viscosity", 0.0);
  require(o.artificial_viscosity >= 0.0, top, "artificial_viscosity", "alpha must be >= 0");
  const std::vector<double> g = top.has("gravity") ? top.numbers("gravity", 2) : std::vector<double>{0.0, -9.81};
  o.gravity_x = g[0];
  o.gravity_y = g[1];
}

void read_time_stepping(const SceneSection& top, Scene& scene) {
  TimeStepOptions& t = scene.solver.time_step;
  t.adaptive = top.choice("time_step", {"adaptive", "fixed"}, "adaptive") == "adaptive";
  t.cfl = top.number("cfl", 0.2);
  require(t.cfl > 0.0 && t.cfl <= 1.0, top, "cfl", "must lie in (0, 1]");
  t.fixed_dt = top.number("dt", 0.0);
  if (!t.adaptive) require(t.fixed_dt > 0.0, top, "dt", "a fixed time step needs dt > 0");
  scene.end_time = top.number("end_time", 1.0);
  require(scene.end_time >= 0.0, top, "end_time", "must be >= 0, got " + std::to_string(scene.end_time));
  // Local time stepping (time/time_bins.hpp): `time_bins: on` or {bins: N}.
  if (const auto bins = top.switchable_section("time_bins")) {
    TimeBinOptions b;
    b.bins = whole_at_least(*bins, "bins", b.bins, 1);
    require(b.bins <= most_time_bins, *bins, "bins",
            "at most " + std::to_string(most_time_bins) + " (steps down to dt / " + std::to_string(1 << (most_time_bins - 1)) + ")");
    bins->finish();
    scene.solver.time_bins = b;
  }
}

// When and what a run writes: the output interval, the frames, the pictures, the movie.
void read_output(const SceneSection& top, Scene& scene) {
  OutputOptions& out = scene.output;
  out.interval = top.number("output_interval", 0.01);
  require(out.interval > 0.0, top, "output_interval", "must be > 0");
  // An impact's peak is shorter than the frames' interval: the probes may sample finer.
  out.probe_interval = top.number("probe_interval", 0.0);
  require(out.probe_interval >= 0.0 && out.probe_interval <= out.interval, top, "probe_interval",
          "must lie in [0, output_interval] (0: the probes sample at the output times only)");
  require(out.probe_interval == 0.0 || scene.end_time / out.probe_interval <= 1e7, top, "probe_interval",
          "more than 10^7 probe rows to end_time: a larger probe_interval, please");
  require(scene.end_time / out.interval <= 1e6, top, "output_interval",
          "at most a million output times (a row, a frame and the stability measures each), got end_time / output_interval = " +
              std::to_string(scene.end_time / out.interval));
  out.vtk = top.choice("vtk", {"on", "off"}, "on") == "on";
  // Pictures after end_time are never reached (a shortened run with --set end_time) and dropped.
  std::map<std::string, double> picture_tags;
  for (double t : top.number_list("pictures")) {
    require(t >= 0.0 && t < max_picture_time, top, "pictures", "picture times must lie in [0, 1e9) s");
    const auto [same, fresh] = picture_tags.emplace(picture_time_tag(t), t);
    require(fresh, top, "pictures",
            "the times " + io::format_double(same->second) + " and " + io::format_double(t) +
                " s name one file (a picture's name gives its time to the millisecond: _t" + same->first + ".png)");
    if (t <= scene.end_time) out.picture_times.push_back(t);
  }
  out.picture_fields = top.words("picture_field", {"pressure"});
  out.movie = top.choice("movie", {"on", "off"}, "off") == "on";
  const std::string range_key = "picture_range";
  if (top.has(range_key)) {
    const std::vector<double> r = top.numbers(range_key, 2);
    require(r[1] > r[0], top, range_key, "expected [min, max] with max > min");
    out.picture_range = std::pair{r[0], r[1]};
  }
}

std::vector<FluidRegion> read_fluids(const SceneSection& top) {
  std::vector<FluidRegion> fluids;
  for (const SceneSection& f : top.sections("fluid")) fluids.push_back(read_fluid(f));
  if (fluids.empty()) top.fail("fluid", "a scene needs at least one fluid region");
  return fluids;
}

Outlet read_outlet(const SceneSection& r, double dp) {
  Outlet outlet{r.has("name") ? r.word("name", "") : r.path(), read_rectangle(r, "rectangle"), std::nullopt};
  if (r.has("velocity")) {
    const std::vector<double> v = r.numbers("velocity", 2);
    require(v[0] != 0.0 || v[1] != 0.0, r, "velocity", "an outflow layer's velocity must not be zero");
    outlet.velocity = std::array<double, 2>{v[0], v[1]};
    require(outlet.region.width() >= dp && outlet.region.height() >= dp, r, "rectangle",
            "an outflow layer must be at least dp thick to hold particles");
    if (r.has("ramp")) {
      outlet.ramp = r.number("ramp");
      require(outlet.ramp >= 0.0, r, "ramp", "the ramp time must be >= 0 (0: the full velocity from t = 0)");
    }
  }
  r.finish();
  return outlet;
}

// An open boundary: `inlet: [x0, y0, x1, y1]` or `outlet: [...]` (the buffer zone), `flow: +x`
// (the direction the fluid crosses it in), and what is prescribed there: `velocity: [vx, vy]`
// and `pressure: p`, expressions of x, y and t; what is absent is extrapolated from the fluid.
Opening read_opening(const SceneSection& r) {
  Opening opening;
  opening.name = r.has("name") ? r.word("name", "") : r.path();
  if (r.has("inlet") == r.has("outlet")) r.fail("inlet", "an open boundary is one inlet: [x0, y0, x1, y1] or outlet: [x0, y0, x1, y1]");
  const std::string key = r.has("inlet") ? "inlet" : "outlet";
  opening.kind = key == "inlet" ? OpeningKind::inlet : OpeningKind::outlet;
  opening.region = read_rectangle(r, key);
  if (!r.has("flow")) r.fail("flow", "an open boundary needs the direction the fluid crosses it in: flow: +x, -x, +y or -y");
  opening.flow = parse_flow_direction(r.choice("flow", {"+x", "-x", "+y", "-y"}, "+x"));
  if (r.has("velocity")) opening.velocity = r.expression_pair("velocity", {"x", "y", "t"}, "0");
  if (r.has("pressure")) opening.pressure = r.expression("pressure", {"x", "y", "t"}, "0");
  if (opening.kind == OpeningKind::inlet && !opening.velocity && !opening.pressure)
    r.fail(key, "an inlet needs its velocity or its pressure prescribed (velocity: [vx, vy], pressure: p): nothing else drives it");
  r.finish();
  return opening;
}

// The domain: given, or the box around the walls and the fluid (unbounded above an open tank);
// its periodic axes; what becomes of fluid that leaves it.
void read_domain(const SceneSection& top, Scene& scene) {
  Domain& d = scene.solver.domain;
  const SceneSection domain = top.section("domain");
  if (domain.has("box")) {
    const Rectangle box = read_rectangle(domain, "box");
    d = {box.x0, box.x1, box.y0, box.y1};
  } else if (!scene.walls.empty()) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    d = {inf, -inf, inf, -inf};
    auto include = [&](const Rectangle& e) {
      d.x_min = std::min(d.x_min, e.x0);
      d.x_max = std::max(d.x_max, e.x1);
      d.y_min = std::min(d.y_min, e.y0);
      d.y_max = std::max(d.y_max, e.y1);
    };
    for (const FluidRegion& f : scene.fluids) include(bounding_box(f.shape));
    for (const Opening& o : scene.openings) include(o.region);
    for (const Wall& w : scene.walls) {
      include(wall_extent(w, scene.dp));
      if (const auto* tank = std::get_if<TankWalls>(&w.shape); tank && !tank->closed_top) d.y_max = inf;
    }
  }
  const std::string periodic = domain.choice("periodic", {"none", "x", "y", "xy"}, "none");
  d.periodic_x = periodic == "x" || periodic == "xy";
  d.periodic_y = periodic == "y" || periodic == "xy";
  const std::string escaped = domain.choice("escaped", {"stop", "remove", "remove_splashes"}, "stop");
  scene.solver.escaped = escaped == "stop" ? EscapePolicy::stop : escaped == "remove" ? EscapePolicy::remove : EscapePolicy::remove_splashes;
  domain.finish();
}

// The regions refinement.near names: an outlet's rectangle, an open boundary's zone, a plate's, a
// segment wall's band.
void resolve_near_regions(const SceneSection& top, Scene& scene) {
  if (!scene.solver.refinement) return;
  std::vector<NearRegion>& near = scene.solver.refinement->near;
  for (std::size_t k = 0; k < near.size(); ++k) {
    const std::string kind = near[k].name.substr(0, near[k].name.find(':')), name = near[k].name.substr(kind.size() + 1);
    const SceneSection entry = top.section("refinement").sections("near")[k];
    bool found = false;
    if (kind == "outlet") {
      for (const Outlet& o : scene.outlets)
        if (o.name == name) near[k].region = o.region, found = true;
    } else if (kind == "opening") {
      for (const Opening& o : scene.openings)
        if (o.name == name) near[k].region = o.region, found = true;
    } else {
      for (const Wall& w : scene.walls) {
        if (w.name != name) continue;
        if (std::holds_alternative<TankWalls>(w.shape)) entry.fail("wall", "the tank " + name + " is walls all round: refine near it with near_walls");
        near[k].region = *wall_solid(w, scene.dp);
        found = true;
      }
    }
    if (!found) entry.fail(kind, "no " + kind + " is named '" + name + "'");
    near[k].name = name;
  }
}

// The checks that need several sections, once all are read.

// Beyond h / c0 (an acoustic Courant number of 1) no explicit SPH step is stable.
void check_fixed_time_step(const SceneSection& top, const Scene& scene) {
  const TimeStepOptions& t = scene.solver.time_step;
  const double limit = scene.h_over_dp * scene.dp / scene.solver.eos.c0;
  if (t.adaptive || t.fixed_dt <= limit) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "%.3g s is %.3g times the acoustic limit h/c0 = %.3g s, beyond which no explicit step is stable "
                "(time_step: adaptive keeps dt at cfl h/c0, cfl %.2g)",
                t.fixed_dt, t.fixed_dt / limit, limit, t.cfl);
  top.fail("dt", text);
}

// What time bins step (time/binned_leapfrog.cpp, binned_verlet.cpp): an integrated density, an h
// that no pass sets from the state of every particle.
void check_time_bins(const SceneSection& top, const Scene& scene) {
  const SolverOptions& o = scene.solver;
  if (!o.time_bins) return;
  if (o.density != DensityForm::continuity)
    top.fail("time_bins", "need density: continuity (a summation (18) would mix densities of different times)");
  const SmoothingLengthForm h = o.smoothing_length.form;
  if (h != SmoothingLengthForm::fixed && h != SmoothingLengthForm::rate)
    top.fail("time_bins", "need h fixed or integrated by (26) (smoothing_length: rate): (24), (25) and AKDE set "
                          "every particle's h at each search, also of particles between their steps");
}

// The methods that work on the integrated density need it: density: continuity.
void check_methods_need_continuity(const SceneSection& top, const Scene& scene) {
  const SolverOptions& o = scene.solver;
  if (o.density == DensityForm::continuity) return;
  if (o.smoothing_length.form == SmoothingLengthForm::rate) {
    const std::string why = "(26) integrates the continuity rate: it needs density: continuity";
    if (top.has_mapping("smoothing_length")) top.section("smoothing_length").fail("form", why);
    top.fail("smoothing_length", why);
  }
  if (o.density_diffusion) top.fail("density_diffusion", "diffuses the integrated density: it needs density: continuity");
  if (o.shepard_interval > 0) top.fail("shepard_filter", "reinitialises the integrated density: it needs density: continuity");
}

// Regions: each must hold particles, none may overlap another, sit inside a wall, or leave a tank
// (discrete checks, on the particles the regions would get).
void check_regions(const SceneSection& top, const Scene& scene) {
  const auto fluid_items = top.sections("fluid");
  for (std::size_t k = 0; k < scene.fluids.size(); ++k) {
    const FluidRegion& f = scene.fluids[k];
    const SceneSection& section = fluid_items[k];
    const std::vector<Point> points = fill_region(f, scene.dp);
    if (points.empty()) section.fail(std::string(shape_name(f.shape)), f.name + " is empty: it holds no particle at spacing dp");
    for (std::size_t j = 0; j < k; ++j) {
      const FluidRegion& other = scene.fluids[j];
      const auto inside_other = [&](Point p) { return region_contains(other, p); };
      const auto inside_this = [&](Point p) { return region_contains(f, p); };
      const std::vector<Point> other_points = fill_region(other, scene.dp);
      if (std::any_of(points.begin(), points.end(), inside_other) || std::any_of(other_points.begin(), other_points.end(), inside_this))
        section.fail(std::string(shape_name(f.shape)), f.name + " overlaps " + other.name);
    }
    for (const Wall& w : scene.walls) {
      if (const auto solid = wall_solid(w, scene.dp);
          solid && std::any_of(points.begin(), points.end(), [&](Point p) { return contains(*solid, p); }))
        section.fail(std::string(shape_name(f.shape)), f.name + " lies (partly) inside the wall " + w.name +
                                                           " (cut the wall out with `except`)");
      if (const auto* tank = std::get_if<TankWalls>(&w.shape); tank && !inside_box(tank->interior, bounding_box(f.shape)))
        section.fail(std::string(shape_name(f.shape)), f.name + " does not fit inside the tank " + w.name +
                                                           " (the region is larger than the tank)");
    }
  }
}

// A periodic axis: finite, a whole number of dp long, at least three kernel radii, with no wall
// across it; and every fluid region inside the domain.
void check_domain(const SceneSection& top, const Scene& scene) {
  const Domain& d = scene.solver.domain;
  const SceneSection domain = top.section("domain");
  const double reach = kernel_support(scene.solver.kernel) * scene.h_over_dp * scene.dp;
  auto check_periodic = [&](bool on, double lo, double hi, const char* axis) {
    if (!on) return;
    if (!std::isfinite(lo) || !std::isfinite(hi))
      domain.fail("periodic", std::string("a periodic ") + axis + " axis needs finite limits: give domain.box");
    const double length = hi - lo, cells = length / scene.dp;
    if (std::abs(cells - std::round(cells)) > 1e-6 * cells)
      domain.fail("periodic", std::string("the periodic length in ") + axis + " (" + std::to_string(length) +
                                  ") is not a whole number of particle spacings dp");
    if (length < 3.0 * reach)
      domain.fail("periodic", std::string("the periodic length in ") + axis + " must be at least 3 kernel radii (" +
                                  std::to_string(3.0 * reach) + ")");
    for (const Wall& w : scene.walls) {
      const Rectangle e = wall_extent(w, scene.dp);
      const bool across = axis[0] == 'x' ? (e.x0 < lo - 1e-12 || e.x1 > hi + 1e-12) : (e.y0 < lo - 1e-12 || e.y1 > hi + 1e-12);
      if (across || std::holds_alternative<TankWalls>(w.shape))
        domain.fail("periodic", std::string("the wall ") + w.name + " lies across the periodic " + axis +
                                    " axis (its particles reach past the periodic boundary)");
    }
  };
  check_periodic(d.periodic_x, d.x_min, d.x_max, "x");
  check_periodic(d.periodic_y, d.y_min, d.y_max, "y");
  for (const FluidRegion& f : scene.fluids) {
    const Rectangle b = bounding_box(f.shape);
    if (!d.contains(b.x0, b.y0) || !d.contains(b.x1, b.y1)) top.fail("domain", f.name + " reaches outside the domain");
  }
}

}  // namespace

std::optional<Shape> wall_solid(const Wall& w, double dp) {
  if (const auto* seg = std::get_if<SegmentWall>(&w.shape)) return segment_wall_region(seg->a, seg->b, dp, w.layers);
  if (const auto* plate = std::get_if<Plate>(&w.shape)) return plate->solid;
  return std::nullopt;
}

std::optional<Shape> wall_penetration_region(const Wall& w, double dp) {
  if (const auto* seg = std::get_if<SegmentWall>(&w.shape)) {
    const double length = std::hypot(seg->b.x - seg->a.x, seg->b.y - seg->a.y);
    const double tx = (seg->b.x - seg->a.x) / length, ty = (seg->b.y - seg->a.y) / length;  // along; into the wall: (ty, -tx)
    const double inset = std::min(0.5 * dp, 0.25 * w.layers * dp), depth = w.layers * dp;
    const auto at = [&](Point p, double along, double in) { return Point{p.x + along * tx + in * ty, p.y + along * ty - in * tx}; };
    return Polygon{{at(seg->a, inset, inset), at(seg->a, inset, depth), at(seg->b, -inset, depth), at(seg->b, -inset, inset)}};
  }
  if (const auto* plate = std::get_if<Plate>(&w.shape)) {
    const Rectangle& r = plate->solid;
    const double inset = std::min({0.5 * dp, 0.25 * r.width(), 0.25 * r.height()});
    return Rectangle{r.x0 + inset, r.y0 + inset, r.x1 - inset, r.y1 - inset};
  }
  return std::nullopt;
}

std::string picture_time_tag(double t) {
  char tag[400];  // the longest double in %f
  std::snprintf(tag, sizeof tag, "%.3f", t);
  return tag;
}

Scene parse_scene(const std::string& yaml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides, KeyCatalogue* keys) {
  YAML::Node root = load_yaml(yaml_text, source_name);
  SceneSource source{source_name, {}, {}, {}, {}, {}};
  for (const std::string& o : overrides) source.overridden.insert(apply_override(root, o));
  source.effective = YAML::Clone(root);
  read_parameters(root, source);
  const auto shared = std::make_shared<const SceneSource>(source);
  const SceneSection top(root, "", shared);
  top.section("parameters");  // read above; marked as known
  read_author_checks(top);

  // A reader each section, in the order their values depend on each other.
  Scene scene;
  scene.source = source_name;
  read_name(top, scene);
  read_resolution(top, scene);
  read_solver_choices(top, scene.solver);
  read_fluid_properties(top, scene.solver);
  read_time_stepping(top, scene);
  read_stability_criteria(top, scene);
  read_output(top, scene);
  scene.fluids = read_fluids(top);
  read_stability_methods(top, scene);  // after the fluids: (25)'s K comes from fluid.0's lattice
  for (const SceneSection& w : top.sections("walls")) scene.walls.push_back(read_wall(w, scene.dp));
  for (const SceneSection& r : top.sections("outlets")) scene.outlets.push_back(read_outlet(r, scene.dp));
  for (const SceneSection& r : top.sections("open_boundaries")) scene.openings.push_back(read_opening(r));
  read_domain(top, scene);
  resolve_near_regions(top, scene);
  for (const SceneSection& p : top.sections("probes")) scene.probes.push_back(read_probe(p, scene));
  scene.analysis = read_analysis(top, scene);
  top.finish();

  // What needs several sections. Before anything is filled with particles, a scene too big for
  // this machine stops.
  check_fixed_time_step(top, scene);
  check_methods_need_continuity(top, scene);
  check_time_bins(top, scene);
  refuse_if_too_big(estimate_run(scene), available_memory_bytes(), std::numeric_limits<double>::infinity());
  check_plates_and_outlets(top, scene);
  check_openings(top, scene);
  check_regions(top, scene);
  check_domain(top, scene);

  YAML::Emitter as_run;
  as_run << YAML::Comment("The scene as run: " + source_name + " with its --set overrides and every default written in") << YAML::Newline
         << shared->effective;
  scene.effective_yaml = std::string(as_run.c_str()) + "\n";
  if (keys)
    for (const auto& [path, info] : shared->keys) {
      KeyInfo& known = (*keys)[path];
      if (known.takes.empty() || known.takes == "value") known.takes = info.takes;
      if (known.fallback.empty()) known.fallback = info.fallback;
      known.rules.insert(info.rules.begin(), info.rules.end());
    }
  return scene;
}

}  // namespace sph
