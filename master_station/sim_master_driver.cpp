#include "sim_master_driver.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "teleop/kinematics/forward_kinematics.hpp"

namespace teleop::master {

SimMasterDriver::SimMasterDriver(const kin::ChainModel& model, const kin::JointVector& q0,
                                 const ik::MasterIkParams& params, const ScriptedMotion& motion)
    : model_(model),
      motion_(motion),
      params_(params),
      ik_(model, params),
      data_(model),
      q_(q0),
      q_previous_(q0) {
  if (!ik_.reset(q0)) throw std::invalid_argument("sim master: invalid initial configuration");
  kin::forwardKinematics(model_, q_, data_);
  base_T_start_ = data_.base_T_ee();
  log_.reserve(static_cast<size_t>(std::ceil(motion_.totalDuration() / motion_.time_step_s)) + 16);
}

void SimMasterDriver::start(std::int64_t /*now_ns*/) { started_ = true; }

void SimMasterDriver::computeNextStep() {
  const double dt = motion_.time_step_s;
  const double t = static_cast<double>(step_ + 1) * dt;
  kin::Transform base_T_desired = base_T_start_;
  base_T_desired.translation() += motion_.displacementAt(t);
  q_next_ = q_;
  kin::forwardKinematics(model_, q_, data_);
  const Eigen::Vector3d previous_ee = data_.base_T_ee().translation();
  const ik::MasterIkResult result = ik_.step(base_T_desired, dt, q_next_);
  kin::forwardKinematics(model_, q_next_, data_);
  next_row_ = {0,
               base_T_desired.translation(),
               data_.base_T_ee().translation(),
               result,
               (ik_.avoidingPoint(q_next_) - params_.obstacle.centre_base).norm(),
               (ik_.jointVolumePoint(q_next_) - ik_.jointVolumeCentre()).norm(),
               q_next_[params_.joint_limit.joint_index],
               (data_.base_T_ee().translation() - previous_ee).norm(),
               (q_next_ - q_).cwiseAbs().maxCoeff()};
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
         "joint_step_max_rad,min_singular_value,extended_min_singular_value,constraint_weight\n";
  out.precision(9);
  for (const LogRow& row : log_) {
    out << row.t_ns << ',' << row.desired.x() << ',' << row.desired.y() << ',' << row.desired.z() << ','
        << row.actual.x() << ',' << row.actual.y() << ',' << row.actual.z() << ','
        << ik::toString(row.result.active_constraint) << ',' << row.constrained_joint << ','
        << row.obstacle_distance << ',' << row.joint_four_distance << ',' << row.result.position_error << ','
        << row.ee_step << ',' << row.joint_step << ',' << row.result.solve.min_singular_value << ','
        << row.result.extended_min_singular_value << ',' << row.result.constraint_weight << '\n';
  }
}

}  // namespace teleop::master
