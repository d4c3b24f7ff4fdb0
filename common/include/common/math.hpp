#pragma once
// The one pi and the one angle wrap of the project.

#include <numbers>

namespace common {

inline constexpr double kPi = std::numbers::pi;

// The angle wrapped to (-pi, pi] (rad), or to (-180, 180] (deg). Exact (std::remainder): an angle already
// inside is returned unchanged, and the result differs from the argument by a whole number of turns.
double wrap_angle_rad(double angle_rad);
double wrap_angle_deg(double angle_deg);

}  // namespace common
