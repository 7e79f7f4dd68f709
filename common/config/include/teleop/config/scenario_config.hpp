#pragma once
#include <optional>
#include <string>
#include <vector>

#include "teleop/bilateral/contact_environment.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/slave_ik_config.hpp"
#include "teleop/ik/master_constraint.hpp"
#include "teleop/ik/master_ik_params.hpp"
#include "teleop/kinematics/types.hpp"
#include "teleop/master/scripted_motion.hpp"

namespace teleop::config {

using TrajectorySegment = master::TrajectorySegment;

/// A scenario's `constraint` words (the files say "jvlc" for the joint volume constraint, the
/// seed's name): the one table the key's declaration and its reader use.
struct ConstraintWord {
  const char* word;
  ik::MasterConstraint constraint;
};
inline constexpr ConstraintWord kScenarioConstraintWords[] = {
    {"none", ik::MasterConstraint::kNone},
    {"joint_limit", ik::MasterConstraint::kJointLimit},
    {"obstacle", ik::MasterConstraint::kObstacle},
    {"jvlc", ik::MasterConstraint::kJointVolume},
};

/// A chapter 6 experiment (or the demo): the master's autonomous EE trajectory from its initial
/// pose (the scripted motion), the constraint that resolves its redundancy, and the slave IK to use.
struct ScenarioConfig : master::ScriptedMotion {
  std::string name;
  std::string description;
  std::string seed_reference;  ///< e.g. "6.1.3, Fig 6.15-6.19"
  /// The master's start configuration [rad] (key master_initial_deg, degrees in the file); unset:
  /// the robot file's initial configuration. The seed fixes none: each scenario says why it chose one.
  std::optional<std::vector<double>> master_initial_q;
  std::string master_initial_where;  ///< "file:line:col: key 'master_initial_deg': " (for errors)
  ik::MasterConstraint constraint =
      ik::MasterConstraint::kNone;  ///< constraint: none | joint_limit | obstacle | jvlc
  std::optional<ik::MasterIkLaw> master_law;
  /// Slave IK overrides (keys of SlaveIkParams), applied over the deployment's slave settings
  /// with applySlaveIkOverrides().
  std::optional<SlaveIkOverrides> slave_ik;
  /// The slave driver the experiment needs ("sim" | "kinematic"), applied over the deployment's
  /// slave_station.driver by the slave station given this scenario; unset: the deployment's.
  std::optional<std::string> slave_driver;
  /// The simulated slave's start joints [rad] (key slave_start_deg, degrees in the file), applied
  /// over the deployment's slave_station.sim_start_deg by the slave station given this scenario
  /// (sim and kinematic drivers only); unset: the deployment's, else the robot file's initial pose.
  std::optional<std::vector<double>> slave_start_q;
  std::string slave_start_where;  ///< "file:line:col: key 'slave_start_deg': " (for errors)
  /// What the simulated slave's EE can touch (key contact, slave base frame): walls of the slave's
  /// world, applied by the slave station to its simulated arm (sim and kinematic drivers), which
  /// reports the contact as joint efforts (docs/bilateral.md). Empty: free space.
  std::vector<bilateral::ContactPlane> contact;
  std::string contact_where;  ///< "file:line:col: key 'contact': " (for errors)
  std::string source_path;
};

/// Loads a file under config/scenarios/. Throws ConfigError.
ScenarioConfig loadScenario(const std::string& path);
/// The same from a parsed file (ConfigNode::loadFile or loadString); source_path is root.file().
ScenarioConfig readScenario(const ConfigNode& root);

/// The master's start configuration for a scenario: its master_initial_deg, or the robot's
/// initial configuration. Throws ConfigError (naming the scenario file, line and key) when the
/// scenario's pose has the wrong joint count or lies outside the robot's joint limits. Set-up only.
kin::JointVector masterStartOf(const ScenarioConfig& scenario, const RobotConfig& robot);
/// The slave's start for a scenario: its slave_start_deg checked likewise against the slave robot
/// (the error names the scenario file, line and key); unset: nullopt. Set-up only.
std::optional<kin::JointVector> slaveStartOf(const ScenarioConfig& scenario, const RobotConfig& robot);

/// The master IK parameters for a scenario: the constraint file's values with only the
/// scenario's constraint enabled, and its update law if it names one.
ik::MasterIkParams applyScenario(const ScenarioConfig& scenario, ik::MasterIkParams params);

}  // namespace teleop::config
