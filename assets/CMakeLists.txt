# The assets library: hull meshes (generated, imported, exported), mesh checks and hydrostatics.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET GLOBAL assimp)  # GLOBAL: bench_mesh uses it too
add_library(assets
  src/mesh_checks.cpp
  src/hydrostatics.cpp
  src/hull_generator.cpp
  src/mesh_io.cpp
  src/hull_asset.cpp
)
target_include_directories(assets PUBLIC include)
target_link_libraries(assets PUBLIC common hydro Eigen3::Eigen PRIVATE PkgConfig::ASSIMP nlohmann_json::nlohmann_json)
shipsim_warnings(assets)
