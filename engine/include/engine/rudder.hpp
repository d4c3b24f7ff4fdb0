#pragma once
// The rudder actuator: commanded -> actual rudder angle, limited in angle and in rate.
// Sign (docs/conventions.md#signs): delta > 0 turns the bow to starboard.

#include <numbers>
#include <optional>
#include <string>

namespace engine {

struct RudderConfig {
  double max_angle_rad = 35.0 * std::numbers::pi / 180.0;  // hard-over angle (rad, 0 < . <= pi/2)
  double max_rate_rad_s =
      2.3 * std::numbers::pi / 180.0;  // steering-gear rate (rad/s, > 0; docs/physics.md#steering-rules)
  bool ideal = false;  // true: the actual angle follows the command at once (still clamped to max_angle_rad),
                       // as in Matsumura's runs (no rudder lag)
};

// Returns nullopt when valid, else a message naming the key and what is expected.
std::optional<std::string> validate(const RudderConfig& config);

class RudderActuator {
 public:
  // Throws std::invalid_argument with validate()'s message when invalid. The initial angle is clamped.
  explicit RudderActuator(const RudderConfig& config = {}, double initial_angle_rad = 0.0);

  // Advances the actuator by dt_s (s, >= 0) towards the commanded angle (rad): the target is the command
  // clamped to
  // +-max_angle; the angle moves towards it by at most max_rate * dt and stops exactly on it (no overshoot).
  // Returns the actual angle (rad).
  double step(double commanded_rad, double dt_s);

  double angle_rad() const { return angle_rad_; }
  // Mean rate over the last step (rad/s; 0 before the first step or after a zero-length step).
  double rate_rad_s() const { return rate_rad_s_; }
  void reset(double angle_rad = 0.0);
  const RudderConfig& config() const { return config_; }

 private:
  RudderConfig config_;
  double angle_rad_ = 0.0;
  double rate_rad_s_ = 0.0;
};

}  // namespace engine
