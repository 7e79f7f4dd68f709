#include "mapper_core.hpp"

#include <chrono>
#include <cmath>

#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/time/duration.hpp"

namespace teleop::mapper {

MapperCore::MapperCore(const kin::ChainModel& master, const kin::ChainModel& slave,
                       const MapperCoreParams& params)
    : master_model_(master),
      slave_model_(slave),
      params_(params),
      mapper_(params.mapping),
      master_data_(master),
      slave_data_(slave),
      velocity_max_(master.velocityMax()),
      q_master_last_(kin::JointVector::Zero(master.jointCount())),
      jump_capacity_rad_(velocity_max_ * params.master_jump_factor *
                             std::chrono::duration<double>(params.master_jump_burst).count() +
                         kin::JointVector::Constant(master.jointCount(), kJumpSlackRad)),
      jump_budget_rad_(jump_capacity_rad_) {}

void MapperCore::engage() {
  if (estopped_) return;  // an e-stop is cleared only by RESET
  engage_in_force_ = true;
  requestAnchor(SlaveAnchor::kSlavePose);
}

void MapperCore::disengage() {
  engage_in_force_ = false;
  anchor_pending_ = false;
  mapper_.disengage();
}

void MapperCore::estop() {
  estopped_ = true;
  disengage();
}

void MapperCore::reset() { estopped_ = false; }

bool MapperCore::setScale(double translation, double rotation) {
  if (!mapping::scaleInRange(translation) || !mapping::scaleInRange(rotation)) {
    ++refused_scales_;
    return false;
  }
  mapping::MappingParams params = mapper_.params();
  params.scale_translation = translation;
  params.scale_rotation = rotation;
  mapper_.setParams(params);  // in range, cannot throw; re-anchors so the target does not jump
  return true;
}

void MapperCore::requestAnchor(SlaveAnchor source) {
  anchor_pending_ = true;
  anchor_source_ = source;
}

bool MapperCore::slaveFresh(std::int64_t now_mono_ns) const {
  return have_slave_ && now_mono_ns - slave_arrival_mono_ns_ <= params_.slave_state_max_age.count();
}

void MapperCore::onSlaveSample(const kin::JointVector& q_slave, std::int64_t now_mono_ns) {
  kin::forwardKinematics(slave_model_, q_slave, slave_data_);
  have_slave_ = true;
  slave_arrival_mono_ns_ = now_mono_ns;
}

void MapperCore::onSlaveHolding() {
  // The slave waits for commands that start at its EE (after its engage, a stream timeout, or an
  // unsafe command): anchor there, but only while the operator's engage is in force.
  if (engage_in_force_) requestAnchor(SlaveAnchor::kSlavePose);
}

void MapperCore::tick(std::int64_t now_mono_ns) {
  if (have_master_ && !master_timed_out_ &&
      now_mono_ns - master_arrival_last_mono_ns_ > params_.master_timeout.count()) {
    master_timed_out_ = true;  // stop commanding: the slave times out and holds
    ++master_timeouts_;
  }
}

void MapperCore::tryAnchor(double time_s, std::int64_t now_mono_ns) {
  const bool continue_targets = anchor_source_ == SlaveAnchor::kLastTarget && mapper_.engaged();
  if (!continue_targets && !slaveFresh(now_mono_ns)) return;  // wait for a live slave's pose
  const kin::Transform slave_anchor = continue_targets ? mapper_.lastTarget() : slave_data_.base_T_ee();
  mapping::MappingOutput output;
  if (mapper_.engage(master_data_.base_T_ee(), slave_anchor, time_s, output) ==
      mapping::MappingStatus::kEngaged) {
    anchor_pending_ = false;
    ++anchors_;
  }
}

MasterOutcome MapperCore::onMasterSample(const kin::JointVector& q_master, double time_s,
                                         std::int64_t now_mono_ns, bool new_writer,
                                         mapping::MappingOutput& output) {
  const bool fresh_start = !have_master_ || master_timed_out_ || new_writer;
  if (fresh_start) {
    jump_budget_rad_ = jump_capacity_rad_;
  } else {
    // The master's own velocity limits bound what a real arm can do, over the time the samples
    // took to arrive (monotonic): a travel budget per joint, refilled with that time.
    const double elapsed_s = std::max(0.0, time::secondsBetween(jump_budget_mono_ns_, now_mono_ns));
    jump_budget_rad_ = (jump_budget_rad_ + velocity_max_ * (params_.master_jump_factor * elapsed_s))
                           .cwiseMin(jump_capacity_rad_);
    jump_budget_mono_ns_ = now_mono_ns;
    for (Eigen::Index j = 0; j < q_master.size(); ++j) {
      if (!(std::abs(q_master[j] - q_master_last_[j]) <= jump_budget_rad_[j])) {
        ++rejected_jumps_;
        jump_pending_ = true;
        return MasterOutcome::kRejectedJump;
      }
    }
    jump_budget_rad_ -= (q_master - q_master_last_).cwiseAbs();
  }
  jump_budget_mono_ns_ = now_mono_ns;
  if ((fresh_start || jump_pending_) && have_master_ && engage_in_force_ && !anchor_pending_) {
    // The master may have moved meanwhile: re-anchor it, and continue from the last target (if
    // the slave timed out too, its holding status re-anchors at its pose instead).
    requestAnchor(SlaveAnchor::kLastTarget);
  }
  master_timed_out_ = false;
  jump_pending_ = false;
  have_master_ = true;
  q_master_last_ = q_master;
  master_arrival_last_mono_ns_ = now_mono_ns;
  kin::forwardKinematics(master_model_, q_master, master_data_);  // eq 4.1: master FK

  if (engage_in_force_ && anchor_pending_) {
    tryAnchor(time_s, now_mono_ns);
    output.slave_base_T_target = mapper_.lastTarget();
    output.twist_slave_base.setZero();
    output.status =
        mapper_.engaged() ? mapping::MappingStatus::kEngaged : mapping::MappingStatus::kDisengaged;
  } else {
    mapper_.update(master_data_.base_T_ee(), time_s, output);  // eqs 4.2-4.3
  }
  if (output.status == mapping::MappingStatus::kEngaged ||
      output.status == mapping::MappingStatus::kDisengaged) {
    return MasterOutcome::kCommand;
  }
  return MasterOutcome::kNoCommand;
}

}  // namespace teleop::mapper
