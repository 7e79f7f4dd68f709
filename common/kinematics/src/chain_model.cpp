#include "teleop/kinematics/chain_model.hpp"

#include <cmath>
#include <stdexcept>

#include "teleop/kinematics/forward_kinematics.hpp"

namespace teleop::kin {
namespace {

bool allFinite(const DhRow& row) {
  return std::isfinite(row.a) && std::isfinite(row.alpha) && std::isfinite(row.d) &&
         std::isfinite(row.theta_offset);
}

}  // namespace

ChainModel::ChainModel(std::string name, std::vector<DhRow> rows, std::vector<JointLimits> limits)
    : name_(std::move(name)), rows_(std::move(rows)), limits_(std::move(limits)) {
  const std::string where = "chain '" + name_ + "': ";
  if (rows_.empty()) throw std::invalid_argument(where + "no D-H rows");
  if (static_cast<int>(rows_.size()) > kMaxRows)
    throw std::invalid_argument(where + "more than " + std::to_string(kMaxRows) + " D-H rows");
  // Joints must appear once each, in order q1..qN, so the joint vector matches the table.
  for (size_t k = 0; k < rows_.size(); ++k) {
    const DhRow& row = rows_[k];
    if (!allFinite(row))
      throw std::invalid_argument(where + "row " + std::to_string(k + 1) + " has a non-finite value");
    if (row.isFixed()) continue;
    if (row.joint != joint_count_)
      throw std::invalid_argument(where + "row " + std::to_string(k + 1) + " drives joint q" +
                                  std::to_string(row.joint + 1) + ", expected q" +
                                  std::to_string(joint_count_ + 1) + " (joints in table order)");
    axis_frame_.push_back(static_cast<int>(k));
    ++joint_count_;
  }
  if (joint_count_ == 0) throw std::invalid_argument(where + "no joint rows");
  for (const DhRow& row : rows_) {
    RowConstants constants;
    constants.cos_alpha = std::cos(row.alpha);
    constants.sin_alpha = std::sin(row.alpha);
    if (row.isFixed()) constants.fixed = dhTransform(row.a, row.alpha, row.d, row.theta_offset);
    row_constants_.push_back(constants);
  }
  if (joint_count_ > kMaxJoints)
    throw std::invalid_argument(where + "more than " + std::to_string(kMaxJoints) + " joints");
  if (static_cast<int>(limits_.size()) != joint_count_)
    throw std::invalid_argument(where + std::to_string(limits_.size()) + " joint limits for " +
                                std::to_string(joint_count_) + " joints");
  for (size_t j = 0; j < limits_.size(); ++j) {
    const JointLimits& l = limits_[j];
    const std::string joint = "q" + std::to_string(j + 1);
    if (!std::isfinite(l.position_min) || !std::isfinite(l.position_max) ||
        !(l.position_min < l.position_max))
      throw std::invalid_argument(where + joint + ": position limits must be finite with min < max");
    if (!std::isfinite(l.velocity_max) || !(l.velocity_max > 0.0))
      throw std::invalid_argument(where + joint + ": velocity limit must be finite and > 0");
    // 0 means "not declared"; anything else must be a usable limit.
    if (!std::isfinite(l.acceleration_max) || l.acceleration_max < 0.0)
      throw std::invalid_argument(where + joint + ": acceleration limit must be finite and > 0 (0: none declared)");
  }
}

int ChainModel::frameIndex(std::string_view frame_name) const {
  if (frame_name == "base" || frame_name == "0") return 0;
  for (size_t k = 0; k < rows_.size(); ++k)
    if (rows_[k].frame == frame_name) return static_cast<int>(k) + 1;
  return -1;
}

JointVector ChainModel::positionMin() const {
  JointVector v(joint_count_);
  for (int j = 0; j < joint_count_; ++j) v[j] = limits(j).position_min;
  return v;
}

JointVector ChainModel::positionMax() const {
  JointVector v(joint_count_);
  for (int j = 0; j < joint_count_; ++j) v[j] = limits(j).position_max;
  return v;
}

JointVector ChainModel::velocityMax() const {
  JointVector v(joint_count_);
  for (int j = 0; j < joint_count_; ++j) v[j] = limits(j).velocity_max;
  return v;
}

JointVector ChainModel::accelerationMax() const {
  JointVector v(joint_count_);
  for (int j = 0; j < joint_count_; ++j) v[j] = limits(j).acceleration_max;
  return v;
}

bool ChainModel::hasAccelerationLimits() const {
  for (const JointLimits& l : limits_) {
    if (!(l.acceleration_max > 0.0)) return false;
  }
  return true;
}

}  // namespace teleop::kin
