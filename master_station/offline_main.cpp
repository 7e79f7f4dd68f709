// teleop-master-offline: the sim master driver (the seed's autonomous mode) run on its own, with
// no DDS and no clock: the same SimMasterDriver and MasterIk steps as teleop-master, one per
// scenario time step, written as master_desired.csv. For choosing scenario parameters (start
// poses, obstacle placement) quickly; the chapter 6 results come from full teleop-launch runs.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "sim_master_driver.hpp"
#include "teleop/config/duration.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"

namespace {

std::vector<double> parseList(const std::string& text, size_t size, const char* what) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(std::stod(item));
  if (values.size() != size) throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(size) + " numbers");
  return values;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"teleop-master-offline: run a scenario's sim master (MasterIk) without DDS, write master_desired.csv"};
  std::string scenario_file, out_file;
  std::string robot_file = std::string(TELEOP_SOURCE_DIR) + "/config/robots/wam.yaml";
  std::string constraints_file = std::string(TELEOP_SOURCE_DIR) + "/config/master/wam_constraints.yaml";
  std::string initial_deg, obstacle_centre, activation, law;
  app.add_option("--scenario", scenario_file, "scenario file")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_file, "CSV to write (columns of master_desired.csv)")->required();
  app.add_option("--robot", robot_file, "master robot file")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--constraints", constraints_file, "master IK / constraints file")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--initial-deg", initial_deg, "override the start pose: 7 comma-separated angles [deg]");
  app.add_option("--obstacle-centre", obstacle_centre, "override the obstacle centre: x,y,z [m], WAM base frame");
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
    for (std::int64_t t = 0; !driver.finished(); t += step_ns) driver.read(t, q, qdot);
    driver.writeLog(out_file);
  } catch (const std::exception& e) {
    std::cerr << "teleop-master-offline: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
