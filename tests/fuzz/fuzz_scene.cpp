// Fuzz target: the scene parser and validator (scenes/scene.hpp), from a memory buffer.

#include <filesystem>

#include "fuzz_targets.hpp"
#include "scenes/diagnostics.hpp"
#include "scenes/scene.hpp"

namespace shipsim_fuzz {

Result fuzz_scene(const std::uint8_t* data, std::size_t size, const std::string& directory) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Result result;
  try {
    const scenes::Scene scene = scenes::parse_scene(text, "fuzz.yaml", directory);
    (void)scenes::resolved_yaml(scene);
    if (scene.engine == scenes::EngineKind::kReference) (void)scenes::reference_setup(scene);
    result.outcome = Outcome::kAccepted;
  } catch (const scenes::SceneError& error) {
    result.message = error.what();
  }
  return result;
}

}  // namespace shipsim_fuzz

#ifdef SHIPSIM_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Relative paths in a fuzzed scene resolve against the scenes folder of the source tree.
  (void)shipsim_fuzz::fuzz_scene(data, size, SHIPSIM_FUZZ_SCENE_DIR);
  return 0;
}
#endif
