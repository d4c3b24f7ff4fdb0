# The engine library: the Bullet world, canal, ship bodies, controllers, events, recorder.
# Double-precision Bullet (PkgConfig::BULLET defines BT_USE_DOUBLE_PRECISION); Bullet stays out of the public
# headers except canal_bodies.hpp (forward declarations only).
add_library(engine STATIC
  src/model_validity.cpp
  src/presets.cpp
  src/ship_model.cpp
  src/simulation.cpp
  src/canal.cpp
  src/clearance.cpp
  src/config_check.cpp
  src/canal_bodies.cpp
  src/rudder.cpp
  src/controllers.cpp
  src/speed_governor.cpp
  src/steady_helm.cpp
  src/hull_shape.cpp
  src/current_field.cpp
  src/wind.cpp
)
target_include_directories(engine PUBLIC include)
target_link_libraries(engine PUBLIC common hydro assets Eigen3::Eigen PRIVATE PkgConfig::BULLET)
target_link_libraries(engine PRIVATE HACD-float64)  # Bullet's HACD (libbullet-extras), hull_shape.cpp
shipsim_warnings(engine)
# clearance.cpp's packed loops give the bits of its plain reference loop (ClearanceProbe::measure_reference)
# only if neither is contracted into fused multiply-adds (possible where -march enables FMA).
set_source_files_properties(src/clearance.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
