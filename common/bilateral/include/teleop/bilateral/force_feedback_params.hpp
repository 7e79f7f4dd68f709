#pragma once
#include <chrono>

#include "teleop/bilateral/force_gate.hpp"
#include "teleop/bilateral/force_limiter.hpp"
#include "teleop/bilateral/master_device.hpp"
#include "teleop/bilateral/passivity_port.hpp"

namespace teleop::bilateral {

/// A deployment's force feedback (section force_feedback, docs/bilateral.md): whether the slave
/// publishes its contact wrench, the mapper maps it to the master and the master station displays
/// it; how it is scaled; the bounds and the gate at the master; and the simulated master device
/// with its modelled hand. Off by default: the system is unilateral unless a deployment says so.
struct ForceFeedbackParams {
  bool enabled = false;
  /// Operator force per slave force [N/N], after the index rotation. ASSUMPTION: 0.1, a 2 m
  /// hydraulic arm's contact forces are tens to hundreds of newtons, a hand feels a few.
  double force_scale = 0.1;
  double max_force = ForceLimits{}.max_force;                      ///< [N] at the operator's hand
  double max_rate = ForceLimits{}.max_rate;                        ///< [N/s]
  std::chrono::nanoseconds max_age = ForceGateParams{}.max_age;    ///< older force samples: zero force
  std::chrono::nanoseconds max_skew = ForceGateParams{}.max_skew;  ///< future-dated: zero force
  /// Time-domain passivity on the channel: the master station's controller damps the displayed
  /// force, the slave station's makes the slave yield along its contact force, each keeping its
  /// port's output energy within the other's input (PassivityPort). false: observers only.
  bool passivity = true;
  double max_damping = PassivityParams{}.max_damping;  ///< [N s/m] (slave units) the master's controller
  /// [m/(N s)] the slave's controller. ASSUMPTION: 0.01, a 100 N contact may yield at 1 m/s (the
  /// slave station caps the yield at half its EE speed bound); 0.001 left the slave port's excess
  /// unremoved over the stations (docs/bilateral.md).
  double max_admittance = 0.01;
  /// [1/s] position drift compensation at the slave: the yield is taken back at this rate
  /// whenever the channel's energy allows (the return passes the same controller), so the slave
  /// comes back onto the master's path. ASSUMPTION: 0, none: measured over the stations
  /// (docs/bilateral.md) only without it is the contact stable at every delay; 0.5 1/s brings the
  /// force at rest back at 0, 100 and 200 ms but swings 4 mm at 20 ms, 2 1/s bounces everywhere.
  double drift_gain = 0.0;
  // The sim master driver's device and hand (MasterDevice).
  double device_mass = MasterDeviceParams{}.mass;
  double device_damping = MasterDeviceParams{}.damping;
  double hand_stiffness = MasterDeviceParams{}.hand_stiffness;
  /// [N s/m] ASSUMPTION: a firm grip; the loop model's 5 let the first impact bounce the light
  /// device faster than the slave's EE speed bound (the slave held).
  double hand_damping = 20.0;

  ForceLimits limits() const { return {max_force, max_rate}; }
  ForceGateParams gate() const { return {max_age, max_skew}; }
  PassivityParams passivityParams() const { return {passivity, max_damping, max_admittance}; }
  MasterDeviceParams device() const { return {device_mass, device_damping, hand_stiffness, hand_damping}; }
};

}  // namespace teleop::bilateral
