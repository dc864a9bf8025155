#include "sph/scene/key_reference.hpp"

#include <utility>
#include <vector>

#include "sph/scene/builtin_scenes.hpp"

namespace sph {

namespace {

// Scenes that between them make the parser read every key: each built-in scene as it is, and the
// dam break with each optional method, form and shape switched on.
std::vector<std::pair<std::string, std::vector<std::string>>> coverage() {
  std::vector<std::pair<std::string, std::vector<std::string>>> scenes;
  for (const BuiltinScene& s : builtin_scenes()) scenes.push_back({std::string(s.name), {}});
  const std::vector<std::vector<std::string>> variants = {
      {"artificial_pressure=on", "repulsion={beta: 1, pairs: all}", "density_diffusion=on", "shifting=on",
       "shepard_filter=on", "time_step=fixed", "dt=1e-5", "picture_range=[0, 1000]", "movie=on",
       "domain={periodic: none, escaped: remove}", "start_damping={until: 0.1, time_scale: 0.02}"},
      {"smoothing_length={form: mass, K: 1.3}", "refinement={velocity_gradient: 10, min_neighbours: 5, merge: on, "
       "zones: [{circle: {centre: [0.1, 0.1], radius: 0.05}}, {ellipse: {centre: [0.1, 0.2], axes: [0.05, 0.02], angle: 30}}, "
       "{polygon: [[0, 0], [0.1, 0], [0, 0.1]]}, {rectangle: [0, 0, 0.05, 0.05]}]}"},
      {"smoothing_length={form: akde, k: 1, eps: 0.5}", "kernel=liq", "liq_x_s=0.3", "integrator=leapfrog"},
      {"integrator=leapfrog", "time_bins={bins: 3}"},
      {"smoothing_length=density", "density=summation", "density_diffusion=off", "shifting=off"},
      {"h_over_dp=1.5", "kernel=wendland", "neighbour_search=quadtree"},
  };
  for (const std::vector<std::string>& sets : variants) scenes.push_back({"dam_break", sets});
  return scenes;
}

std::string escape_bars(std::string text) {
  for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2) text.replace(at, 1, "\\|");
  return text;
}

}  // namespace

KeyCatalogue key_catalogue() {
  KeyCatalogue keys;
  for (const auto& [name, sets] : coverage()) {
    const SceneText text = load_scene_text(name);
    parse_scene(text.yaml, text.source, sets, &keys);
  }
  return keys;
}

std::string key_reference(const KeyCatalogue& keys) {
  std::string table =
      "Scene keys, as the parser reads them (sph keys; what each one means: docs/guide/scenes.md).\n"
      "N is a list index: walls.N.layers is the layers of any wall.\n\n"
      "| key | takes | default | rules |\n|---|---|---|---|\n";
  for (const auto& [path, info] : keys) {
    std::string rules;
    for (const std::string& r : info.rules) rules += (rules.empty() ? "" : "; ") + r;
    table += "| `" + path + "` | " + escape_bars(info.takes) + " | " + escape_bars(info.fallback) + " | " + escape_bars(rules) + " |\n";
  }
  return table;
}

}  // namespace sph
