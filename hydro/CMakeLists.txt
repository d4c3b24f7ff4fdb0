# The hydro library: force models and estimators from the source papers. Eigen only: no Bullet, no rendering.
add_library(hydro
  src/csv.cpp
)
target_include_directories(hydro PUBLIC include)
target_link_libraries(hydro PUBLIC Eigen3::Eigen)
shipsim_warnings(hydro)
