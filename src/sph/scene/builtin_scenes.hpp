#pragma once
// The scenes compiled into the binary, written in the same YAML as any scene file.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

struct BuiltinScene {
  std::string_view name;
  std::string_view summary;
  std::string_view yaml;
};

const std::vector<BuiltinScene>& builtin_scenes();
// The built-in scene of that name, or nullopt.
std::optional<BuiltinScene> find_builtin_scene(std::string_view name);

// A scene's YAML and where it came from: `scene` is a file if one exists at that path, else the
// name of a built-in scene. Throws SceneError if it is neither or cannot be read.
struct SceneText {
  std::string yaml, source;
};
SceneText load_scene_text(const std::string& scene);

}  // namespace sph
