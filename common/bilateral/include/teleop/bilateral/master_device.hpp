#pragma once
#include <Eigen/Core>

namespace teleop::bilateral {

/// A master device under an operator's hand, per Cartesian axis (docs/bilateral.md): the device
/// is a mass with viscous friction, m a = f_hand + f_reflected - b v, and the operator a
/// spring-damper hand pulling it toward where the person means to go, f_hand = k_h (x_ref - x) +
/// b_h (v_ref - v) (the standard operator model of haptics). So a reflected force changes the
/// device's motion as it would a person's hand.
struct MasterDeviceParams {
  double mass = 0.5;            ///< [kg] moving mass per axis. ASSUMPTION: a desktop haptic arm
  double damping = 1.0;         ///< [N s/m] its friction. ASSUMPTION
  double hand_stiffness = 400.0;  ///< [N/m] a gripping hand. ASSUMPTION
  double hand_damping = 5.0;      ///< [N s/m]. ASSUMPTION
};

class MasterDevice {
 public:
  /// Throws std::invalid_argument unless mass > 0 and the others >= 0, all finite. Set-up only.
  MasterDevice(const MasterDeviceParams& params, const Eigen::Vector3d& start);

  /// One step of dt [s] (semi-implicit Euler): the hand pulls toward x_ref moving at v_ref, the
  /// reflected force pushes. Non-finite input or dt: nothing moves (returns false).
  bool step(const Eigen::Vector3d& x_ref, const Eigen::Vector3d& v_ref, const Eigen::Vector3d& reflected, double dt);

  const Eigen::Vector3d& position() const { return x_; }
  const Eigen::Vector3d& velocity() const { return v_; }
  /// The hand's force of the last step [N].
  const Eigen::Vector3d& handForce() const { return hand_; }

 private:
  MasterDeviceParams params_;
  Eigen::Vector3d x_;
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand_ = Eigen::Vector3d::Zero();
};

}  // namespace teleop::bilateral
