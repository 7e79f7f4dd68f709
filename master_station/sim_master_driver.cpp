#include "sim_master_driver.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "teleop/bilateral/ee_wrench.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"

namespace teleop::master {

SimMasterDriver::SimMasterDriver(const kin::ChainModel& model, const kin::JointVector& q0,
                                 const ik::MasterIkParams& params, const ScriptedMotion& motion)
    : model_(model),
      motion_(motion),
      params_(params),
      ik_(model, params),
      data_(model),
      q_(q0),
      q_previous_(q0),
      jacobian_base_(6, model.jointCount()) {
  if (!ik_.reset(q0)) throw std::invalid_argument("sim master: invalid initial configuration");
  kin::forwardKinematics(model_, q_, data_);
  base_T_start_ = data_.base_T_ee();
  log_.reserve(static_cast<size_t>(std::ceil(motion_.totalDuration() / motion_.time_step_s)) + 16);
}

void SimMasterDriver::start(std::int64_t /*now_ns*/) { started_ = true; }

void SimMasterDriver::holdByHand(const bilateral::MasterDeviceParams& device) {
  device_.emplace(device, base_T_start_.translation());
}

bool SimMasterDriver::displayEffort(const kin::JointVector& tau, double /*dt*/) {
  if (!device_ || tau.size() != q_.size()) return false;
  kin::forwardKinematics(model_, q_, data_);
  kin::jacobianBase(model_, data_, jacobian_base_);
  bilateral::EeWrench wrench;
  bilateral::wrenchFromJointEfforts(jacobian_base_, tau, wrench);  // zero for a non-finite torque
  displayed_ = wrench.force;
  return true;
}

void SimMasterDriver::computeNextStep() {
  const double dt = motion_.time_step_s;
  const double t = static_cast<double>(step_ + 1) * dt;
  kin::Transform base_T_desired = base_T_start_;
  const Eigen::Vector3d path = base_T_start_.translation() + motion_.displacementAt(t);
  base_T_desired.translation() = path;
  if (device_) {
    // The hand pulls the device toward the path, the displayed force pushes it back; the arm
    // follows the device.
    const Eigen::Vector3d path_velocity = (motion_.displacementAt(t) - motion_.displacementAt(t - dt)) / dt;
    device_->step(path, path_velocity, displayed_, dt);
    base_T_desired.translation() = device_->position();
  }
  q_next_ = q_;
  kin::forwardKinematics(model_, q_, data_);
  const Eigen::Vector3d previous_ee = data_.base_T_ee().translation();
  ik::MasterIkResult result = ik_.step(base_T_desired, dt, q_next_);
  // The arm is the device: a few more steps toward it, so that the force acts where the arm is
  // (the closed-loop IK alone lags by its gain). ASSUMPTION: 0.1 mm is the device's own precision.
  constexpr int kDeviceSteps = 8;
  constexpr double kDeviceTolerance = 1e-4;
  for (int i = 1; device_ && i < kDeviceSteps && result.position_error > kDeviceTolerance; ++i)
    result = ik_.step(base_T_desired, dt, q_next_);
  kin::forwardKinematics(model_, q_next_, data_);
  next_row_ = {0,
               base_T_desired.translation(),
               data_.base_T_ee().translation(),
               result,
               (ik_.avoidingPoint(q_next_) - params_.obstacle.centre_base).norm(),
               (ik_.jointVolumePoint(q_next_) - ik_.jointVolumeCentre()).norm(),
               q_next_[params_.joint_limit.joint_index],
               (data_.base_T_ee().translation() - previous_ee).norm(),
               (q_next_ - q_).cwiseAbs().maxCoeff(),
               path,
               displayed_};
  next_ready_ = true;
}

void SimMasterDriver::prepareNext() {
  if (started_ && !finished_ && !next_ready_) computeNextStep();
}

bool SimMasterDriver::read(std::int64_t now_ns, kin::JointVector& q, kin::JointVector& qdot) {
  const double dt = motion_.time_step_s;
  q_previous_ = q_;  // holding still (not started or finished): zero velocity
  if (started_ && !finished_) {
    if (!next_ready_) computeNextStep();  // the first step, or a caller without prepareNext()
    next_ready_ = false;
    ++step_;
    q_ = q_next_;
    if (log_.size() < log_.capacity()) {
      next_row_.t_ns = now_ns;
      log_.push_back(next_row_);
    }
    finished_ = static_cast<double>(step_) * dt >= motion_.totalDuration();
  }
  q = q_;
  qdot = (q_ - q_previous_) / dt;
  return true;
}

void SimMasterDriver::writeLog(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t_ns,desired_x,desired_y,desired_z,actual_x,actual_y,actual_z,active_constraint,"
         "constrained_joint_rad,obstacle_distance_m,joint_four_distance_m,position_error_m,ee_step_m,"
         "joint_step_max_rad,min_singular_value,extended_min_singular_value,constraint_weight,path_x,path_y,"
         "path_z,"
         "displayed_fx,displayed_fy,displayed_fz\n";
  out.precision(9);
  for (const LogRow& row : log_) {
    out << row.t_ns << ',' << row.desired.x() << ',' << row.desired.y() << ',' << row.desired.z() << ','
        << row.actual.x() << ',' << row.actual.y() << ',' << row.actual.z() << ','
        << ik::toString(row.result.active_constraint) << ',' << row.constrained_joint << ','
        << row.obstacle_distance << ',' << row.joint_four_distance << ',' << row.result.position_error << ','
        << row.ee_step << ',' << row.joint_step << ',' << row.result.solve.min_singular_value << ','
        << row.result.extended_min_singular_value << ',' << row.result.constraint_weight << ','
        << row.path.x() << ',' << row.path.y() << ',' << row.path.z() << ',' << row.displayed.x() << ','
        << row.displayed.y() << ',' << row.displayed.z() << '\n';
  }
}

}  // namespace teleop::master
