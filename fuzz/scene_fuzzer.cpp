// libFuzzer target: any bytes as a scene file. parse_scene must either return a scene or throw
// SceneError (a message naming the key); anything else — a crash, a hang, another exception, a
// sanitizer report — is a bug. Run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sph/scene/scene.hpp"

// Scenes the size estimate admits are built by the parser's checks: keep them small.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("SPH_MEMORY_BUDGET_GB", "0.2", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sph::Scene scene = sph::parse_scene(text, "fuzz.yaml");
    (void)scene;
  } catch (const sph::SceneError&) {
  }
  return 0;
}
