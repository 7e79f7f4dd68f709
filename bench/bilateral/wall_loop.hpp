#pragma once
// The bilateral loop of docs/bilateral.md as a model, for the benchmark and its tests: a master
// device (mass and damping) held by a modelled operator (a spring-damper hand pulling toward a
// reference that moves into a wall), the communication channel (a delay each way, the velocity
// to the slave and the contact force and passivity energies back), a kinematic slave (it moves
// as commanded, as the kinematic driver) and a stiff wall. Along one axis, through the 3-D cores.
// Not the stations: no DDS, no clock, one 1 kHz loop.
#include <vector>

#include "teleop/bilateral/contact_environment.hpp"
#include "teleop/bilateral/force_limiter.hpp"
#include "teleop/bilateral/master_device.hpp"
#include "teleop/bilateral/passivity_port.hpp"

namespace teleop::bench {

struct WallLoopParams {
  double dt = 0.001;                 ///< [s] loop period (1 kHz, a haptic rate)
  double round_trip_delay_s = 0.0;   ///< [s] split evenly between the two directions
  bool passivity = false;            ///< the passivity controllers on (observers always run)
  bilateral::PassivityParams passivity_params;
  bilateral::ForceLimits limits;     ///< the bound on the operator's force
  bilateral::MasterDeviceParams device;  ///< the device and the operator's hand
  double approach_speed = 0.05;      ///< [m/s] the hand's reference, toward the wall (the seed's 5 cm/s)
  double push_depth = 0.01;          ///< [m] the reference stops this far beyond the wall
  double start_gap = 0.02;           ///< [m] free space between the EE and the wall at the start
  double wall_stiffness = 20000.0;   ///< [N/m] a stiff wall. ASSUMPTION
  double wall_damping = 10.0;        ///< [N s/m]. ASSUMPTION
  double force_scale = 1.0;          ///< the reflected force's scale
  double duration_s = 6.0;
};

struct WallLoopResult {
  std::vector<double> t, master_x, slave_x, slave_force, master_force, channel_energy;
  double max_penetration = 0.0;      ///< [m] deepest slave penetration into the wall
  double max_master_force = 0.0;     ///< [N] largest force at the operator's hand
  double first_swing = 0.0;          ///< [m] peak-to-peak of the slave position in the 1 s after first contact
  double last_swing = 0.0;           ///< [m] peak-to-peak in the last second
  double min_channel_energy = 0.0;   ///< [J] E_in - E_out of the channel, lowest (< 0: the channel made energy)
  double dissipated = 0.0;           ///< [J] removed by both passivity controllers
  double final_drift = 0.0;          ///< [m] master minus slave position at the end (the controllers' drift)
  double final_operator_force = 0.0; ///< [N] the force at the operator's hand at the end
  /// [N] transparency: RMS of (the operator's force - the slave's contact force at the same
  /// instant) from the first contact on (0: the operator feels exactly what the slave touches)
  double force_tracking_rms = 0.0;
  bool contact = false;              ///< the slave touched the wall
};

/// Runs the loop for params.duration_s. Throws std::invalid_argument for bad params.
WallLoopResult runWallLoop(const WallLoopParams& params);

}  // namespace teleop::bench
