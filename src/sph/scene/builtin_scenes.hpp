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

}  // namespace sph
