// teleop-master-offline: the sim master driver (the seed's autonomous mode) run on its own, with
// no DDS and no clock: the same SimMasterDriver and MasterIk steps as teleop-master, one per
// scenario time step, written as master_desired.csv. For choosing scenario parameters (start
// poses, obstacle placement) quickly; the chapter 6 results come from full teleop-launch runs.
// With --slave-out it also runs the rest of the chain the seed simulated: the deployment's CSPM
// mapping (eqs 4.2-4.3) and slave IK (with the scenario's overrides) on a kinematic slave (the arm
// is where the IK puts it), for choosing the slave's start pose; no safety rules of the slave
// station (its set-point limits) act here.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "sim_master_driver.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/duration.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/ik/master_ik.hpp"
#include "teleop/ik/slave_ik.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/mapping/cartesian_mapper.hpp"

namespace {

/// Comma-separated numbers; `size` of them (0: any number, checked by the caller).
std::vector<double> parseList(const std::string& text, size_t size, const char* what) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(std::stod(item));
  if (size != 0 && values.size() != size) throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(size) + " numbers");
  return values;
}

/// The slave side of the offline chain: master EE pose -> CSPM target -> slave IK -> kinematic arm.
class OfflineSlave {
 public:
  /// The slave starts at the scenario's slave_start_deg (checked against the slave robot), else at
  /// the robot file's initial pose.
  OfflineSlave(const teleop::config::DeploymentConfig& deployment, const teleop::config::ScenarioConfig& scenario)
      : robot_(teleop::config::loadRobotConfig(deployment.slave_robot_file)),
        mapper_(deployment.mapper.mapping),
        ik_(robot_.model, scenario.slave_ik ? teleop::config::applySlaveIkOverrides(*scenario.slave_ik, deployment.slave.ik)
                                            : deployment.slave.ik),
        data_(robot_.model),
        q_(teleop::config::slaveStartOf(scenario, robot_).value_or(robot_.initial_q)) {}

  /// One master sample; the first engages (anchors at the slave's start). Writes a CSV row.
  void follow(const teleop::kin::Transform& master_base_T_ee, double t, std::FILE* out) {
    teleop::mapping::MappingOutput command;
    if (!mapper_.engaged()) {
      teleop::kin::forwardKinematics(robot_.model, q_, data_);
      mapper_.engage(master_base_T_ee, data_.base_T_ee(), t, command);
    } else {
      mapper_.update(master_base_T_ee, t, command);
    }
    const teleop::ik::SolveResult result = ik_.solve(command.slave_base_T_target, q_);
    teleop::kin::forwardKinematics(robot_.model, q_, data_);
    const Eigen::Vector3d p = data_.base_T_ee().translation();
    const Eigen::Vector3d target = command.slave_base_T_target.translation();
    std::fprintf(out, "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6e,%.6e", t, target.x(), target.y(), target.z(), p.x(),
                 p.y(), p.z(), (target - p).norm(), ik_.minSingularValue());
    for (int j = 0; j < q_.size(); ++j) std::fprintf(out, ",%.6f", q_[j]);
    std::fprintf(out, ",%d\n", static_cast<int>(result.status));
  }

  void header(std::FILE* out) const {
    std::fprintf(out, "t_s,target_x,target_y,target_z,actual_x,actual_y,actual_z,position_error_m,min_singular_value");
    for (int j = 0; j < q_.size(); ++j) std::fprintf(out, ",q%d_rad", j + 1);
    std::fprintf(out, ",ik_status\n");
  }

 private:
  teleop::config::RobotConfig robot_;
  teleop::mapping::CartesianMapper mapper_;
  teleop::ik::SlaveIk ik_;
  teleop::kin::ChainData data_;
  teleop::kin::JointVector q_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"teleop-master-offline: run a scenario's sim master (MasterIk) without DDS, write master_desired.csv"};
  std::string scenario_file, out_file;
  std::string robot_file = std::string(TELEOP_SOURCE_DIR) + "/config/robots/wam.yaml";
  std::string constraints_file = std::string(TELEOP_SOURCE_DIR) + "/config/master/wam_constraints.yaml";
  std::string initial_deg, obstacle_centre, centre_from_start, activation, law;
  app.add_option("--scenario", scenario_file, "scenario file")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_file, "CSV to write (columns of master_desired.csv)")->required();
  app.add_option("--robot", robot_file, "master robot file")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--constraints", constraints_file, "master IK / constraints file")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--initial-deg", initial_deg, "override the start pose: 7 comma-separated angles [deg]");
  app.add_option("--obstacle-centre", obstacle_centre, "override the obstacle centre: x,y,z [m], WAM base frame");
  app.add_option("--obstacle-centre-from-start", centre_from_start,
                 "place the obstacle centre at the avoiding point's start position plus dx,dy,dz [m] (base frame); "
                 "prints the centre used")
      ->excludes("--obstacle-centre");
  std::string slave_out, slave_start_deg;
  std::string deployment_file = std::string(TELEOP_SOURCE_DIR) + "/config/deployments/local.yaml";
  app.add_option("--slave-out", slave_out,
                 "also run the mapping and slave IK on a kinematic slave; its CSV (target, actual, error, joints)");
  app.add_option("--deployment", deployment_file, "with --slave-out: mapping, slave robot and IK from this deployment")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  app.add_option("--slave-start-deg", slave_start_deg,
                 "with --slave-out: the slave's start joints [deg] (default: the scenario's slave_start_deg, else "
                 "the robot file's)");
  app.add_option("--activation", activation, "override the activation: switch or blend");
  app.add_option("--law", law, "override the law: transpose or dls");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto robot = teleop::config::loadRobotConfig(robot_file);
    const auto scenario = teleop::config::loadScenario(scenario_file);
    auto params = teleop::config::applyScenario(scenario, teleop::config::loadMasterIkParams(constraints_file));
    teleop::kin::JointVector q0 = teleop::config::masterStartOf(scenario, robot);
    if (!initial_deg.empty()) {
      const auto v = parseList(initial_deg, static_cast<size_t>(q0.size()), "--initial-deg");
      for (int j = 0; j < q0.size(); ++j) q0[j] = v[static_cast<size_t>(j)] * M_PI / 180.0;
    }
    if (!obstacle_centre.empty()) {
      const auto v = parseList(obstacle_centre, 3, "--obstacle-centre");
      params.obstacle.centre_base = {v[0], v[1], v[2]};
    }
    if (!centre_from_start.empty()) {
      // The same avoiding point (eq 4.25's p_o) as the constraint's, at the start pose.
      const auto v = parseList(centre_from_start, 3, "--obstacle-centre-from-start");
      teleop::ik::MasterIk ik(robot.model, params);
      params.obstacle.centre_base = ik.avoidingPoint(q0) + Eigen::Vector3d(v[0], v[1], v[2]);
      const Eigen::Vector3d& c = params.obstacle.centre_base;
      std::printf("obstacle centre: %.4f,%.4f,%.4f\n", c.x(), c.y(), c.z());
    }
    if (!activation.empty()) {
      const auto a = teleop::ik::constraintActivationFromString(activation);
      if (!a) throw std::invalid_argument("--activation: switch or blend");
      params.activation = *a;
    }
    if (!law.empty()) {
      const auto l = teleop::ik::masterIkLawFromString(law);
      if (!l) throw std::invalid_argument("--law: transpose or dls");
      params.law = *l;
    }
    teleop::master::SimMasterDriver driver(robot.model, q0, params, scenario);
    driver.start(0);
    teleop::kin::JointVector q(q0.size()), qdot(q0.size());
    const std::int64_t step_ns = teleop::config::secondsToDuration(scenario.time_step_s).count();
    std::optional<OfflineSlave> slave;
    std::FILE* slave_csv = nullptr;
    if (!slave_out.empty()) {
      teleop::config::ScenarioConfig chain = scenario;
      if (!slave_start_deg.empty()) {
        chain.slave_start_q = parseList(slave_start_deg, 0, "--slave-start-deg");  // its size: checked against the robot
        for (double& v : *chain.slave_start_q) v *= M_PI / 180.0;
        chain.slave_start_where = "--slave-start-deg: ";
      }
      slave.emplace(teleop::config::loadDeployment(deployment_file), chain);
      slave_csv = std::fopen(slave_out.c_str(), "w");
      if (!slave_csv) throw std::runtime_error(slave_out + ": cannot write");
      slave->header(slave_csv);
    }
    teleop::kin::ChainData master_data(robot.model);
    for (std::int64_t t = 0; !driver.finished(); t += step_ns) {
      driver.read(t, q, qdot);
      if (slave) {
        teleop::kin::forwardKinematics(robot.model, q, master_data);
        slave->follow(master_data.base_T_ee(), static_cast<double>(t) * 1e-9, slave_csv);
      }
    }
    if (slave_csv) std::fclose(slave_csv);
    driver.writeLog(out_file);
  } catch (const std::exception& e) {
    std::cerr << "teleop-master-offline: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
