# The assets library: hull meshes (generated, imported, exported), mesh checks and hydrostatics.
add_library(assets INTERFACE)
target_include_directories(assets INTERFACE include)
target_link_libraries(assets INTERFACE hydro Eigen3::Eigen)
