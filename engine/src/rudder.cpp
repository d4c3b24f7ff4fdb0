#include "engine/rudder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace engine {

std::optional<std::string> validate(const RudderConfig& config) {
  std::ostringstream msg;
  if (!(config.max_angle_rad > 0.0 && config.max_angle_rad <= std::numbers::pi / 2.0)) {
    msg << "rudder.max_angle_rad = " << config.max_angle_rad << ": expected 0 < max_angle_rad <= pi/2";
    return msg.str();
  }
  if (!config.ideal && !(config.max_rate_rad_s > 0.0 && std::isfinite(config.max_rate_rad_s))) {
    msg << "rudder.max_rate_rad_s = " << config.max_rate_rad_s
        << ": expected a finite rate > 0 (or ideal = true)";
    return msg.str();
  }
  return std::nullopt;
}

RudderActuator::RudderActuator(const RudderConfig& config, double initial_angle_rad) : config_(config) {
  if (auto error = validate(config)) throw std::invalid_argument(*error);
  reset(initial_angle_rad);
}

void RudderActuator::reset(double angle_rad) {
  angle_rad_ = std::clamp(angle_rad, -config_.max_angle_rad, config_.max_angle_rad);
  rate_rad_s_ = 0.0;
}

double RudderActuator::step(double commanded_rad, double dt_s) {
  // Target: the command within the hard-over limits (a NaN command holds the rudder).
  const double target = std::isnan(commanded_rad)
                            ? angle_rad_
                            : std::clamp(commanded_rad, -config_.max_angle_rad, config_.max_angle_rad);
  const double previous = angle_rad_;
  if (config_.ideal) {
    angle_rad_ = target;
  } else {
    // Move at the full rate and stop exactly on the target.
    const double max_change = config_.max_rate_rad_s * std::max(dt_s, 0.0);
    angle_rad_ += std::clamp(target - angle_rad_, -max_change, max_change);
  }
  rate_rad_s_ = dt_s > 0.0 ? (angle_rad_ - previous) / dt_s : 0.0;
  return angle_rad_;
}

}  // namespace engine
