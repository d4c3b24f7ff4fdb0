#pragma once
// Physical constants and the unit conversions allowed at the edges (scene files, CLI, reports).
// Inside the code everything is SI: m, s, kg, N, rad (docs/conventions.md#units).

#include "common/math.hpp"

namespace hydro {

inline constexpr double kGravity_m_s2 = 9.81;           // standard gravity used throughout (m/s^2)
inline constexpr double kSeaWaterDensity_kg_m3 = 1025;  // Matsumura 1977: 104.5 kgf s^2/m^4
using common::kPi;                                      // the one pi (common/math.hpp)

inline constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

constexpr double knots_to_m_s(double speed_kn) { return speed_kn * kMetresPerSecondPerKnot; }
constexpr double m_s_to_knots(double speed_m_s) { return speed_m_s / kMetresPerSecondPerKnot; }
constexpr double deg_to_rad(double angle_deg) { return angle_deg * kPi / 180.0; }
constexpr double rad_to_deg(double angle_rad) { return angle_rad * 180.0 / kPi; }

}  // namespace hydro
