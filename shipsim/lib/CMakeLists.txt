# shipsim_core: what the command's subcommands share and tests and benchmarks need too: a run folder read
# into render's plain snapshot. It links scenes (the scene, canal and hull geometry) and render; render itself
# never sees scenes, engine or Bullet.
add_library(shipsim_core STATIC
  src/run_folder.cpp
)
target_include_directories(shipsim_core PUBLIC include)
target_link_libraries(shipsim_core PUBLIC scenes render PRIVATE assets common hydro nlohmann_json::nlohmann_json)
shipsim_warnings(shipsim_core)
