#pragma once
#include <Eigen/Core>

namespace teleop::bilateral {

/// Parameters of one passivity controller (docs/bilateral.md).
struct PassivityParams {
  bool enabled = true;  ///< false: the observer only (energies measured, nothing changed)
  /// Largest damping the force-side controller adds [N s/m]: near zero velocity the damping that
  /// would remove an energy excess grows without bound; beyond this the excess is left (counted
  /// in PassivityPort::unremoved()).
  double max_damping = 500.0;
  /// Largest admittance the velocity-side controller adds [m/(N s)], likewise near zero force.
  double max_admittance = 0.05;
};

/// One port of the time-domain passivity network over the communication channel (Ryu, Kwon and
/// Hannaford 2004; the network form of Artigas, Ryu, Preusche and Hirzinger 2011). Each side
/// integrates the power at its own port of the channel into the energy that entered the channel
/// there (E_in) and the energy the channel put out there (E_out), sends E_in to the other side,
/// and keeps its E_out within the other side's E_in as received (older, through the delay):
///   E_out_local(k) <= E_in_remote(k - T)                              (channel passive)
/// A remote energy that stops arriving stays at its last value, which only makes the controller
/// dissipate more. The two causalities of a position-force teleoperator:
///   master side, force out: the channel applies force F to the master device moving at v;
///     power out P = F . v; the controller is a damper in parallel along the force,
///     F' = F - alpha v_f with v_f = (v . F/|F|) F/|F| (motion across the force is not damped);
///   slave side, velocity out: the channel commands velocity v to the slave whose EE feels the
///     contact force f_e; power out P = -f_e . v; the controller is an admittance in series,
///     v' = v + beta f_e (the slave yields along the contact force).
/// Real-time safe: no allocation, never NaN (non-finite inputs pass nothing: zero out).
class PassivityPort {
 public:
  /// Throws std::invalid_argument for non-finite or negative limits. Set-up only.
  explicit PassivityPort(const PassivityParams& params);

  /// Master side, one cycle of dt [s]: the force to apply to the device, given the channel's
  /// force, the device's velocity and the slave side's E_in as last received.
  Eigen::Vector3d passForce(const Eigen::Vector3d& force, const Eigen::Vector3d& velocity, double remote_energy_in,
                            double dt);
  /// Slave side, one cycle of dt [s]: the velocity to command, given the channel's velocity, the
  /// contact force on the slave's EE and the master side's E_in as last received.
  Eigen::Vector3d passVelocity(const Eigen::Vector3d& velocity, const Eigen::Vector3d& contact_force,
                               double remote_energy_in, double dt);

  double energyIn() const { return energy_in_; }    ///< [J] entered the channel here (send it over)
  double energyOut() const { return energy_out_; }  ///< [J] the channel put out here
  double dissipated() const { return dissipated_; }  ///< [J] removed by the controller
  /// [J] the largest excess of E_out over the remote E_in the controller could not remove
  /// (its damping or admittance at the limit); 0 while the channel stays passive.
  double unremoved() const { return unremoved_; }
  /// The last cycle's added damping [N s/m] (force side) or admittance [m/(N s)] (velocity side).
  double lastGain() const { return last_gain_; }
  const PassivityParams& params() const { return params_; }

 private:
  /// Both causalities: the channel's output y (force or velocity) and its power conjugate c at
  /// the port (P = y . c); y' = y - g c with the gain g (at most max_gain) that removes the excess.
  Eigen::Vector3d limitPower(const Eigen::Vector3d& output, const Eigen::Vector3d& conjugate, double max_gain,
                             double remote_energy_in, double dt);
  /// Books one cycle's power after the controller acted.
  void book(double power, double remote_energy_in, double dt);

  PassivityParams params_;
  double energy_in_ = 0.0;
  double energy_out_ = 0.0;
  double dissipated_ = 0.0;
  double unremoved_ = 0.0;
  double last_gain_ = 0.0;
};

}  // namespace teleop::bilateral
