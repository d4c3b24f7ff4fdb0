#include "common/math.hpp"

#include <cmath>

namespace common {

namespace {

// std::remainder is exact and gives [-half_turn, half_turn]; -half_turn moves to +half_turn.
double wrap(double angle, double half_turn) {
  const double wrapped = std::remainder(angle, 2.0 * half_turn);
  return wrapped <= -half_turn ? wrapped + 2.0 * half_turn : wrapped;
}

}  // namespace

double wrap_angle_rad(double angle_rad) { return wrap(angle_rad, kPi); }
double wrap_angle_deg(double angle_deg) { return wrap(angle_deg, 180.0); }

}  // namespace common
