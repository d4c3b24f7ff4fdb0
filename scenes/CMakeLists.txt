# The scenes library: the scene format (schema), its validator, the conversion to engine::ScenarioConfig,
# the runner shared by shipsim's run/check/sweep/trial commands, and the sweep machinery.
find_package(yaml-cpp REQUIRED)
add_library(scenes STATIC
  src/diagnostics.cpp
  src/document.cpp
  src/schema.cpp
  src/scene.cpp
  src/runner.cpp
  src/sweep.cpp
  src/progress.cpp
  src/outputs.cpp
  src/trial.cpp
)
target_include_directories(scenes PUBLIC include)
target_link_libraries(scenes PUBLIC common engine hydro yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
shipsim_warnings(scenes)
