#pragma once
#include <optional>
#include <string>
#include <vector>

#include "master_driver.hpp"
#include "teleop/bilateral/master_device.hpp"
#include "teleop/ik/master_ik.hpp"
#include "teleop/master/scripted_motion.hpp"

namespace teleop::master {

/// The seed's autonomous mode (chapter 6): the EE follows the scenario's straight-line
/// trajectory from its initial pose with the orientation held, and the constrained WAM IK
/// (MasterIk, eqs 4.29-4.33) turns it into joints, one step per cycle of motion.time_step_s.
/// With holdByHand() (force feedback) the EE is a device held by a modelled operator's hand
/// (bilateral::MasterDevice): the hand pulls toward the scenario's path, the force the station
/// displays pushes back, and the IK follows the device, as a person's arm would give way to a
/// wall the slave touches.
/// Keeps a log of desired and actual EE positions and constraint distances (preallocated),
/// written as CSV by writeLog() after the run.
class SimMasterDriver final : public MasterDriver {
 public:
  SimMasterDriver(const kin::ChainModel& model, const kin::JointVector& q0, const ik::MasterIkParams& params,
                  const ScriptedMotion& motion);

  void start(std::int64_t now_ns) override;
  bool read(std::int64_t now_ns, kin::JointVector& q, kin::JointVector& qdot) override;
  bool finished() const override { return finished_; }
  /// Runs the next step's IK ahead of the read() that returns it (same steps, same order).
  void prepareNext() override;
  /// The device and hand (force feedback on); before start().
  void holdByHand(const bilateral::MasterDeviceParams& device);
  bool displaysForce() const override { return device_.has_value(); }
  /// The joint torques of the reflected force: the force f with J^T f = tau at the current joints
  /// pushes on the device from the next step on. False (nothing displayed) without a device or
  /// for a torque of another joint count.
  bool displayEffort(const kin::JointVector& tau, double dt) override;

  /// Writes the log as CSV: t_ns, desired x y z, actual x y z [m] (WAM base frame), active
  /// constraint, constrained joint [rad], obstacle distance [m], joint-four distance [m], then
  /// per cycle the EE position error [m], the EE step [m] and largest joint step [rad] since the
  /// previous cycle, the smallest singular values of J and of the extended J_e, the active row's
  /// weight; then the path the hand pulls toward x y z [m] (the desired position itself without
  /// a device) and the displayed force x y z [N]. Teardown only.
  void writeLog(const std::string& path) const;

 private:
  struct LogRow {
    std::int64_t t_ns;
    Eigen::Vector3d desired;
    Eigen::Vector3d actual;
    ik::MasterIkResult result;
    double obstacle_distance;    ///< avoiding point to the obstacle centre [m], constraint on or off
    double joint_four_distance;  ///< joint four's centre to its position at start [m]
    double constrained_joint;    ///< the joint-limit constraint's joint [rad]
    double ee_step;              ///< |p(t) - p(t - dt)|: the EE's move in this cycle [m]
    double joint_step;           ///< max_j |q_j(t) - q_j(t - dt)| [rad]
    Eigen::Vector3d path;        ///< the scenario's path at t (the hand's reference) [m]
    Eigen::Vector3d displayed;   ///< the force the station displayed [N]
  };

  kin::ChainModel model_;
  ScriptedMotion motion_;
  ik::MasterIkParams params_;
  ik::MasterIk ik_;
  kin::ChainData data_;
  kin::Transform base_T_start_;
  /// Computes step step_ + 1 into q_next_ and next_row_ (all but its time stamp).
  void computeNextStep();

  kin::JointVector q_, q_previous_, q_next_;
  std::optional<bilateral::MasterDevice> device_;
  Eigen::Vector3d displayed_ = Eigen::Vector3d::Zero();  ///< the newest displayed force [N]
  kin::Jacobian jacobian_base_;
  LogRow next_row_{};
  bool next_ready_ = false;  ///< q_next_ holds step step_ + 1
  bool started_ = false;
  bool finished_ = false;
  long step_ = 0;
  std::vector<LogRow> log_;
};

}  // namespace teleop::master
