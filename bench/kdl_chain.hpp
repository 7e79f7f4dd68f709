#pragma once
// Conversions between the project's D-H chains and Orocos KDL, for the benchmarks only.

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::bench {

/// KDL chain with one segment per D-H row of `model`: a joint row becomes
/// Segment(Joint(RotZ), Frame::DH(a, alpha, d, theta_offset)), so its pose is
/// Rot_z(q) * DH(theta_offset) = DH(q + theta_offset) (eq 3.1, standard D-H); a fixed row becomes a
/// Joint::None segment. Throws std::invalid_argument if the joint rows are not numbered 0..N-1 in
/// row order (KDL numbers joints in chain order). Set-up only.
KDL::Chain toKdlChain(const kin::ChainModel& model);

KDL::JntArray toKdl(const kin::JointVector& q);
KDL::Frame toKdl(const kin::Transform& a_T_b);
kin::Transform fromKdl(const KDL::Frame& a_T_b);
kin::JointVector fromKdl(const KDL::JntArray& q);

}  // namespace teleop::bench
