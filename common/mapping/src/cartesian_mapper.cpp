#include "teleop/mapping/cartesian_mapper.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "teleop/kinematics/pose_error.hpp"
#include "teleop/kinematics/rigid_transform.hpp"
#include "teleop/mapping/cspm_step.hpp"

namespace teleop::mapping {
namespace {

MappingStatus checkPose(const kin::Transform& pose) {
  if (!pose.matrix().allFinite()) return MappingStatus::kRejectedNonFinitePose;
  if (!kin::isRotation(pose.linear())) return MappingStatus::kRejectedInvalidRotation;
  return MappingStatus::kEngaged;  // "acceptable"; the caller decides the final status
}

MappingParams orthonormalised(const MappingParams& params) {
  validateMappingParams(params);
  MappingParams stored = params;
  // Validated to within kin::kRotationTolerance; store an exact rotation so the slave path is an
  // exact rigid image of the master path.
  stored.slave_base_R_master_base =
      Eigen::Quaterniond(params.slave_base_R_master_base).normalized().toRotationMatrix();
  return stored;
}

}  // namespace

CartesianMapper::CartesianMapper(const MappingParams& params) : params_(orthonormalised(params)) {}

void CartesianMapper::setParams(const MappingParams& params) {
  params_ = orthonormalised(params);  // throws before any state changes
  if (engaged_) {
    // Re-anchor where the commands are, so new scales apply to motion from now on only.
    slave_base_T_anchor_ = last_target_;
    master_base_T_anchor_ = master_base_T_last_;
  }
}

MappingStatus CartesianMapper::engage(const kin::Transform& master_base_T_ee,
                                      const kin::Transform& slave_base_T_ee, double time,
                                      MappingOutput& output) {
  MappingStatus check = checkPose(master_base_T_ee);
  if (check == MappingStatus::kEngaged) check = checkPose(slave_base_T_ee);
  if (check == MappingStatus::kEngaged && !std::isfinite(time)) check = MappingStatus::kRejectedNonPositiveDt;
  if (check != MappingStatus::kEngaged) {
    holdOutput(check, output);
    return check;
  }
  engaged_ = true;
  master_base_T_anchor_ = master_base_T_ee;
  slave_base_T_anchor_ = slave_base_T_ee;
  master_base_T_last_ = master_base_T_ee;
  last_target_ = slave_base_T_ee;
  last_time_ = time;
  output.status = MappingStatus::kEngaged;
  output.slave_base_T_target = last_target_;
  output.twist_slave_base.setZero();
  output.dt = 0.0;
  return output.status;
}

void CartesianMapper::disengage() { engaged_ = false; }

MappingStatus CartesianMapper::update(const kin::Transform& master_base_T_ee, double time,
                                      MappingOutput& output) {
  const MappingStatus check = checkPose(master_base_T_ee);
  if (check != MappingStatus::kEngaged) {
    holdOutput(check, output);
    return check;
  }
  if (!engaged_) {
    holdOutput(MappingStatus::kDisengaged, output);
    return MappingStatus::kDisengaged;
  }
  const double dt = time - last_time_;
  // Written so NaN fails too; an infinite dt would give a zero twist that hides a stale stream.
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    holdOutput(MappingStatus::kRejectedNonPositiveDt, output);
    return MappingStatus::kRejectedNonPositiveDt;
  }

  const kin::Transform target =
      slaveTarget(slave_base_T_anchor_, master_base_T_anchor_, master_base_T_ee, params_);
  // eq 4.2 applied to the target path: equals eq 4.3 of the master twist (see class comment)
  // and always agrees with consecutive targets.
  output.twist_slave_base = kin::twistBetween(last_target_, target, dt);
  output.slave_base_T_target = target;
  output.status = MappingStatus::kEngaged;
  output.dt = dt;

  last_target_ = target;
  master_base_T_last_ = master_base_T_ee;
  last_time_ = time;
  return output.status;
}

void CartesianMapper::holdOutput(MappingStatus status, MappingOutput& output) const {
  output.status = status;
  output.slave_base_T_target = last_target_;
  output.twist_slave_base.setZero();
  output.dt = 0.0;
}

}  // namespace teleop::mapping
