// teleop-kin: the kinematics of a robot file from the command line, as JSON.
//   fk        EE pose in the base frame for given joints
//   jacobian  geometric Jacobian (6 x N, base frame, rows vx vy vz wx wy wz at the EE origin)
//   ik        joints reaching a target pose, with the slave IK solvers
// Exit codes: 0 success, 1 config error or IK failure, 2 wrong arguments.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "number_list.hpp"
#include "urdf_writer.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/ik/slave_ik.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"

namespace {

using nlohmann::json;
using teleop::kin::JointVector;
using teleop::kin::Transform;

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

/// Wrong arguments: reported with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

JointVector parseJoints(const std::string& text, int joint_count, const std::string& option) {
  std::string error;
  const auto values = teleop::tools::parseNumberList(text, error);
  if (!values) throw UsageError(option + ": " + error);
  if (static_cast<int>(values->size()) != joint_count) {
    throw UsageError(option + ": " + std::to_string(values->size()) + " values for a robot with " +
                     std::to_string(joint_count) + " joints");
  }
  JointVector q(joint_count);
  for (int j = 0; j < joint_count; ++j) q[j] = (*values)[static_cast<size_t>(j)];
  return q;
}

json poseJson(const Transform& base_T_ee) {
  const Eigen::Vector3d p = base_T_ee.translation();
  const Eigen::Matrix3d r = base_T_ee.linear();
  json rotation = json::array();
  for (int i = 0; i < 3; ++i) rotation.push_back({r(i, 0), r(i, 1), r(i, 2)});
  return {{"position", {p.x(), p.y(), p.z()}}, {"rotation", rotation}};
}

Transform poseFromJson(const std::string& text) {
  Transform pose = Transform::Identity();
  try {
    const json doc = json::parse(text);
    const auto& p = doc.at("position");
    const auto& r = doc.at("rotation");
    if (p.size() != 3 || r.size() != 3) throw UsageError("--target: position needs 3 values, rotation 3 rows");
    for (int i = 0; i < 3; ++i) {
      pose.translation()[i] = p.at(static_cast<size_t>(i)).get<double>();
      if (r.at(static_cast<size_t>(i)).size() != 3) throw UsageError("--target: rotation rows need 3 values");
      for (int k = 0; k < 3; ++k) pose.linear()(i, k) = r.at(static_cast<size_t>(i)).at(static_cast<size_t>(k)).get<double>();
    }
  } catch (const json::exception& e) {
    throw UsageError(std::string("--target: not a pose JSON: ") + e.what());
  }
  return pose;
}

/// Target as x,y,z (orientation of the seed pose kept), x,y,z,roll,pitch,yaw (fixed-axis XYZ,
/// [rad]), 12 numbers (x,y,z then the rotation matrix row by row), or the JSON printed by `fk`.
Transform parseTarget(const std::string& text, const Transform& seed_pose) {
  if (!text.empty() && text.front() == '{') return poseFromJson(text);
  std::string error;
  const auto v = teleop::tools::parseNumberList(text, error);
  if (!v) throw UsageError("--target: " + error);
  Transform pose = seed_pose;
  if (v->size() != 3 && v->size() != 6 && v->size() != 12) {
    throw UsageError("--target: " + std::to_string(v->size()) +
                     " values (expected 3: x,y,z; 6: x,y,z,roll,pitch,yaw; or 12: x,y,z and a rotation matrix)");
  }
  pose.translation() = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  if (v->size() == 6) {
    pose.linear() = (Eigen::AngleAxisd((*v)[5], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd((*v)[4], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd((*v)[3], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  } else if (v->size() == 12) {
    for (int i = 0; i < 9; ++i) pose.linear()(i / 3, i % 3) = (*v)[static_cast<size_t>(3 + i)];
  }
  const Eigen::Matrix3d r = pose.linear();
  if (!(r.transpose() * r - Eigen::Matrix3d::Identity()).isZero(1e-6) || r.determinant() < 0.0) {
    throw UsageError("--target: rotation is not a proper rotation matrix");
  }
  return pose;
}

struct Options {
  std::string robot_file;
  std::string joints;
  std::string target;
  std::string seed;
  // The slave IK's own defaults (ik::SlaveIkParams), shown by --help.
  std::string solver = teleop::ik::toString(teleop::ik::SlaveIkParams{}.method);
  double damping = teleop::ik::SlaveIkParams{}.damping;
  int max_iterations = teleop::ik::SlaveIkParams{}.max_iterations;
  double tolerance = teleop::ik::SlaveIkParams{}.tolerance;
  double orientation_weight = teleop::ik::SlaveIkParams{}.orientation_weight;
};

void addRobotOption(CLI::App* command, Options& options) {
  command->add_option("--robot", options.robot_file, "robot file, e.g. config/robots/titan.yaml")
      ->required()
      ->check(CLI::ExistingFile);
}

int runFk(const Options& options) {
  const auto robot = teleop::config::loadRobotConfig(options.robot_file);
  teleop::kin::ChainData data(robot.model);
  teleop::kin::forwardKinematics(robot.model, parseJoints(options.joints, robot.model.jointCount(), "--joints"), data);
  std::cout << poseJson(data.base_T_ee()).dump() << "\n";
  return 0;
}

int runJacobian(const Options& options) {
  const auto robot = teleop::config::loadRobotConfig(options.robot_file);
  teleop::kin::ChainData data(robot.model);
  teleop::kin::forwardKinematics(robot.model, parseJoints(options.joints, robot.model.jointCount(), "--joints"), data);
  teleop::kin::Jacobian jacobian_base;
  teleop::kin::jacobianBase(robot.model, data, jacobian_base);
  json rows = json::array();
  for (int i = 0; i < 6; ++i) {
    json row = json::array();
    for (int j = 0; j < jacobian_base.cols(); ++j) row.push_back(jacobian_base(i, j));
    rows.push_back(row);
  }
  std::cout << json{{"jacobian", rows}}.dump() << "\n";
  return 0;
}

int runIk(const Options& options) {
  const auto robot = teleop::config::loadRobotConfig(options.robot_file);
  const int n = robot.model.jointCount();
  if (n != 6) {
    throw UsageError("ik: the slave IK solves 6-joint robots; '" + robot.model.name() + "' has " +
                     std::to_string(n) + " joints");
  }
  teleop::ik::SlaveIkParams params;
  const auto method = teleop::ik::slaveIkMethodFromString(options.solver);
  if (!method) throw UsageError("--solver: unknown solver '" + options.solver + "' (expected pinv, dls, transpose or adaptive_dls)");
  params.method = *method;
  params.damping = options.damping;
  params.max_iterations = options.max_iterations;
  params.tolerance = options.tolerance;
  params.orientation_weight = options.orientation_weight;
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  JointVector q = options.seed.empty() ? robot.initial_q : parseJoints(options.seed, n, "--seed");
  teleop::kin::ChainData data(robot.model);
  teleop::kin::forwardKinematics(robot.model, q, data);
  const Transform base_T_target = parseTarget(options.target, data.base_T_ee());

  teleop::ik::SlaveIk solver(robot.model, params);
  const teleop::ik::SolveResult result = solver.solve(base_T_target, q);
  json joints = json::array();
  for (int j = 0; j < n; ++j) joints.push_back(q[j]);
  std::cout << json{{"joints", joints},
                    {"status", teleop::ik::toString(result.status)},
                    {"residual", result.residual},
                    {"iterations", result.iterations},
                    {"min_singular_value", solver.minSingularValue()},
                    {"solver", teleop::ik::toString(params.method)}}
                   .dump()
            << "\n";
  return result.status == teleop::ik::SolveStatus::kConverged ? 0 : kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"teleop-kin: forward kinematics, Jacobian and inverse kinematics of a robot file, as JSON"};
  app.require_subcommand(1);
  Options options;

  CLI::App* fk = app.add_subcommand("fk", "EE pose in the base frame: {\"position\": [x,y,z] m, \"rotation\": 3x3}");
  addRobotOption(fk, options);
  fk->add_option("--joints", options.joints, "joint angles q1,...,qN [rad]")->required();

  CLI::App* jac = app.add_subcommand("jacobian", "geometric Jacobian, rows vx,vy,vz,wx,wy,wz, base frame, EE origin");
  addRobotOption(jac, options);
  jac->add_option("--joints", options.joints, "joint angles q1,...,qN [rad]")->required();

  CLI::App* ik = app.add_subcommand("ik", "joints reaching a target EE pose (6-joint robots)");
  addRobotOption(ik, options);
  ik->add_option("--target", options.target,
                 "x,y,z [m] (seed orientation kept) | x,y,z,roll,pitch,yaw [rad] | x,y,z + 9 rotation entries | "
                 "the JSON printed by fk")
      ->required();
  ik->add_option("--solver", options.solver, "pinv | dls | transpose | adaptive_dls")->capture_default_str();
  ik->add_option("--seed", options.seed, "start joints q1,...,qN [rad] (default: the robot's initial_deg)");
  ik->add_option("--damping", options.damping, "DLS damping lambda [m] (the default: chapter 6.2's)")->capture_default_str();
  ik->add_option("--max-iterations", options.max_iterations, "iteration budget")->capture_default_str();
  ik->add_option("--tolerance", options.tolerance, "convergence tolerance on the weighted error [m]")->capture_default_str();
  ik->add_option("--orientation-weight", options.orientation_weight, "metres per radian of orientation error")->capture_default_str();

  CLI::App* urdf = app.add_subcommand("urdf", "the robot file's chain as URDF on standard output (joint names, limits "
                                               "and velocities from the file; check_urdf accepts it)");
  addRobotOption(urdf, options);
  teleop::urdf::UrdfOptions urdf_options;
  urdf->add_option("--effort", urdf_options.effort_nm,
                   "every joint's <limit effort> [N m]: the robot files give none (0: not known)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e7));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  }

  try {
    if (fk->parsed()) return runFk(options);
    if (jac->parsed()) return runJacobian(options);
    if (urdf->parsed()) {
      std::cout << teleop::urdf::toUrdf(teleop::config::loadRobotConfig(options.robot_file), urdf_options);
      return 0;
    }
    return runIk(options);
  } catch (const UsageError& e) {
    std::cerr << "teleop-kin: " << e.what() << "\nRun with --help for usage.\n";
    return kExitUsage;
  } catch (const teleop::config::ConfigError& e) {
    std::cerr << "teleop-kin: " << e.what() << "\n";
    return kExitFailure;
  }
}
