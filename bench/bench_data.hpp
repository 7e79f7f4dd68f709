#pragma once
// Shared inputs of the kinematics benchmarks: the same chains, configurations, targets and seeds
// for the project's code and for KDL, generated once from fixed random seeds.

#include <cstdint>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <string>
#include <vector>

#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/kinematics/types.hpp"

namespace teleop::bench {

/// Random joint configurations per chain, used cyclically by the FK and Jacobian cases.
constexpr int kConfigCount = 256;
/// Position-IK problems per chain (targets and seeds), used cyclically; success rates are over all.
constexpr int kIkProblemCount = 200;
/// Each seed is its target's configuration plus a uniform perturbation of at most this [rad] per
/// joint, clamped to the limits. ASSUMPTION: 0.3 rad is a large per-call error for a tracking IK
/// but keeps the problems in the basin where a local solver is expected to converge.
constexpr double kSeedPerturbationRad = 0.3;
/// FK and Jacobian of both sides must agree to this on every configuration, or nothing runs.
constexpr double kAgreementTolerance = 1e-9;

/// One position-IK problem, in both libraries' types: a reachable target (FK of q_target) and a
/// seed near q_target.
struct IkProblem {
  kin::JointVector q_target;
  kin::Transform base_T_target;
  KDL::Frame base_T_target_kdl;
  kin::JointVector seed;
  KDL::JntArray seed_kdl;
};

/// A chain with its KDL twin and its random inputs.
struct BenchRobot {
  std::string name;
  kin::ChainModel model;
  kin::JointVector initial_q;
  KDL::Chain chain;
  std::vector<kin::JointVector> configs;  ///< uniform within the position limits
  std::vector<KDL::JntArray> configs_kdl;
  std::vector<IkProblem> problems;
};

/// Robot from a file under config/robots/ (loadRobotConfig), with random inputs from `seed`.
BenchRobot loadBenchRobot(const std::string& path, std::uint32_t seed);

/// Generic revolute chain with `joint_count` joints for the growth cases: alpha alternating
/// +pi/2, -pi/2; a uniform in [0.2, 0.4] m; d uniform in [0, 0.1] m; theta offsets uniform in
/// [-0.5, 0.5] rad; limits +-pi. The table is random but fixed by `seed`.
BenchRobot makeGenericChain(int joint_count, std::uint32_t seed);

/// Largest absolute differences between the project's and KDL's results over robot.configs.
struct Agreement {
  double fk_max_error = 0.0;        ///< over the 3x4 pose entries [m or 1]
  double jacobian_max_error = 0.0;  ///< over the 6xN Jacobian entries
  bool ok() const { return fk_max_error <= kAgreementTolerance && jacobian_max_error <= kAgreementTolerance; }
};
Agreement checkAgreement(const BenchRobot& robot);

/// |[p_d - p; w rotvec(R_d R^T)]| at q: the project's convergence measure (SlaveIk), used to judge
/// every solver's result the same way.
double weightedResidual(const BenchRobot& robot, kin::ChainData& data, const kin::Transform& base_T_target,
                        const kin::JointVector& q, double orientation_weight);

/// True if every joint of q is within the model's position limits (to 1e-12 rad).
bool withinLimits(const kin::ChainModel& model, const kin::JointVector& q);

/// Path of a file of the source tree (TELEOP_SOURCE_DIR), e.g. "config/robots/titan.yaml".
std::string sourcePath(const std::string& relative);

}  // namespace teleop::bench
