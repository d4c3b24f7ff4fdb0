#pragma once
// The immutable model of one ship (MuJoCo's split, docs/development.md): particulars, mass and inertia, the
// manoeuvring model dimensionalised at the run's speed, roll, heave and pitch restoring, the points where the
// lateral forces act, and the hull points used for clearances. Built once from a ShipConfig; the Simulation
// keeps the mutable state. All values SI; body frame x forward, y starboard, z down, origin at G.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "engine/config.hpp"
#include "hydro/derivatives.hpp"
#include "hydro/force_model.hpp"
#include "hydro/roll.hpp"
#include "hydro/surge.hpp"

namespace engine {

class ShipModel {
 public:
  // Validates and precomputes. speed_m_s is the linearisation speed U (> 0) at which the derivatives, the
  // Nomoto indices and the wall forces are dimensionalised (the reference integrator's convention).
  // Throws ConfigError naming the field ("ship.Cb", ...) and the expected range.
  ShipModel(const ShipConfig& ship, const EnvironmentConfig& environment, double speed_m_s);

  const ShipConfig& config() const { return config_; }
  // The force model of this ship (hydro/force_model.hpp), built from the accessors below: the engine
  // evaluates it every substep and converts its accelerations into Bullet forces.
  const hydro::ShipForceModel& force_model() const { return *force_model_; }
  const EnvironmentConfig& environment() const { return environment_; }
  double speed_m_s() const { return speed_m_s_; }

  // ---- Mass properties ----
  double displacement_m3() const { return displacement_m3_; }  // Cb L B d (m^3)
  double mass_kg() const { return mass_kg_; }                  // rho Cb L B d (kg), Bullet's scalar mass
  // Inertia the Bullet body carries (kg m^2, body axes): roll M kappa^2 (kappa includes the added inertia),
  // pitch M kappa_y^2 (1 + a55/I), yaw (I_z - N_rdot) of the model (so contact impulses see the yaw inertia
  // the hydro model uses).
  const Eigen::Vector3d& body_inertia_kg_m2() const { return body_inertia_kg_m2_; }

  // ---- Sway-yaw model ----
  HydroModelKind kind() const { return config_.hydro.kind; }
  // The prime derivatives actually used (kLinearDerivatives; also the source of Nomoto kFromDerivatives).
  const hydro::PrimeDerivatives& prime_derivatives() const { return prime_; }
  // The derivatives dimensionalised at speed_m_s(). In Nomoto mode the yaw entries are the equivalent ones
  // (N_r = -I/T, N_delta = I K/T, N_v = 0) so that counter-rudder controllers work in both modes.
  const hydro::DimensionalDerivatives& derivatives() const {
    return force_model_->manoeuvring().derivatives();
  }
  double nomoto_K_per_s() const { return nomoto_K_per_s_; }  // K (1/s): given, derived, or from Motora
  double nomoto_T_s() const { return nomoto_T_s_; }          // T (s)
  double pivot_point_m() const { return pivot_point_m_; }    // l_p forward of G (m), Nomoto mode
  // Sway relaxation time in Nomoto mode (m - Y_vdot)/|Y_v| (s): how fast v returns to -l_p r after a
  // wall-force disturbance.
  double nomoto_sway_time_s() const { return nomoto_sway_time_s_; }

  // ---- Surge (SurgeModel::kPropulsion) ----
  // Resistance and propeller force, self-propelled at speed_m_s() (hydro/surge.hpp); built for every surge
  // model, used by kPropulsion. With kPropulsion the sway-yaw forces are evaluated at the current surge
  // speed: the linear damping terms scale with u / U and the rudder and wall forces with (u / U)^2 (the prime
  // system), u clamped at 0 (the linear model says nothing of a ship going astern).
  const hydro::SurgeParameters& surge() const { return force_model_->manoeuvring().surge(); }

  // ---- Rudder ----
  double rudder_area_m2() const { return rudder_area_m2_; }
  // Centre of pressure of the rudder, body frame (m): x aft negative, z below G positive.
  const Eigen::Vector3d& p_GR_B_m() const { return p_GR_B_m_; }
  // Rudder side force per rad (N/rad, starboard +): the model's Y_delta (negative: delta > 0 pushes the stern
  // to port). In Nomoto mode -0.5 rho A_R U^2 C_n/delta (Motora's slope).
  double rudder_force_N_per_rad() const { return force_model_->manoeuvring().rudder_force_N_per_rad(); }
  // Where the hull's lateral force acts: body z below G (m) (at hull_force_height_above_keel_over_d d).
  double hull_force_z_B_m() const { return hull_force_z_B_m_; }

  // ---- Roll ----
  const hydro::RollModel& roll() const { return roll_; }
  double roll_gyradius_m() const { return roll_gyradius_m_; }

  // ---- Heave and pitch about the floating equilibrium ----
  double waterplane_area_m2() const { return waterplane_area_m2_; }  // Cw L B (m^2)
  // Restoring, damping and mass of heave and pitch (the force model's, also when they are locked).
  const hydro::HeavePitchParameters& heave_pitch() const { return heave_pitch_; }
  double heave_stiffness_N_m() const { return heave_pitch_.heave_stiffness_N_m; }  // rho g A_w (N/m)
  double heave_mass_kg() const { return heave_pitch_.heave_mass_kg; }              // M (1 + a33/M) (kg)
  double heave_damping_N_s_m() const { return heave_pitch_.heave_damping_N_s_m; }  // 2 zeta sqrt(k m) (N s/m)
  double longitudinal_gm_m() const { return longitudinal_gm_m_; }  // GM_L = KB + I_L/nabla - KG (m)
  double pitch_stiffness_N_m() const { return heave_pitch_.pitch_stiffness_N_m; }  // M g GM_L (N m/rad)
  double pitch_inertia_kg_m2() const { return heave_pitch_.pitch_inertia_kg_m2; }  // I_yy (1 + a55/I_yy)
  double pitch_damping_N_m_s() const { return heave_pitch_.pitch_damping_N_m_s; }  // 2 zeta sqrt(k I)
  // Depth of G below the water surface at the static draft, even keel: d - KG (m, + down).
  double static_G_depth_m() const { return config_.d_m - config_.KG_m; }

  // ---- Geometry ----
  // Half-breadth of the hull form at body x (m forward of G ~ midships) at the waterline and at the keel (m).
  double waterline_half_breadth_m(double x_m) const;
  double keel_half_breadth_m(double x_m) const;
  // Points of the collision hull, body frame (m): stations along the length, each with deck and keel corners.
  const std::vector<Eigen::Vector3d>& hull_points_B_m() const { return hull_points_B_m_; }
  // A few points (keel corners at bow, midships, stern; bilge; waterline shoulders) used for the bank and bed
  // clearances, body frame (m).
  const std::vector<Eigen::Vector3d>& clearance_points_B_m() const { return clearance_points_B_m_; }

 private:
  ShipConfig config_;
  EnvironmentConfig environment_;
  double speed_m_s_ = 0;
  double displacement_m3_ = 0, mass_kg_ = 0;
  Eigen::Vector3d body_inertia_kg_m2_ = Eigen::Vector3d::Zero();
  hydro::PrimeDerivatives prime_;
  double nomoto_K_per_s_ = 0, nomoto_T_s_ = 0, pivot_point_m_ = 0, nomoto_sway_time_s_ = 0;
  double rudder_area_m2_ = 0;
  Eigen::Vector3d p_GR_B_m_ = Eigen::Vector3d::Zero();
  double hull_force_z_B_m_ = 0;
  hydro::RollModel roll_;
  double roll_gyradius_m_ = 0;
  double waterplane_area_m2_ = 0, longitudinal_gm_m_ = 0;
  hydro::HeavePitchParameters heave_pitch_;
  double waterline_exponent_ = 0;
  std::vector<Eigen::Vector3d> hull_points_B_m_;
  std::vector<Eigen::Vector3d> clearance_points_B_m_;
  std::shared_ptr<const hydro::ShipForceModel> force_model_;  // immutable: copies share it
};

}  // namespace engine
