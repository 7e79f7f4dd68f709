// Deployment, scenario, master-constraint, slave-IK and mapping configuration: every shipped file
// loads, every file in tests/data/bad_deployments/ fails with the error its first line announces
// ("# expect: <text>"), the scenario trajectory's displacement and duration, and applyScenario().
#include "teleop/config/deployment_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "bound_warnings.hpp"
#include "expected_error.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/mapping_config.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/parameter_reader.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/config/slave_ik_config.hpp"
#include "teleop/ik/master_ik.hpp"
#include "teleop/ik/slave_ik.hpp"
#include "teleop/process/transport_config_reader.hpp"

namespace teleop::config {
namespace {

const std::string kSourceDir = TELEOP_SOURCE_DIR;

std::vector<std::filesystem::path> yamlFilesIn(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool isRotation(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
         std::abs(r.determinant() - 1.0) < 1e-9;
}

// ---------------------------------------------------------------------------------------------
// Shipped files

TEST(DeploymentConfig, EveryShippedDeploymentLoads) {
  const auto files = yamlFilesIn(kSourceDir + "/config/deployments");
  ASSERT_GE(files.size(), 6u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    std::optional<DeploymentConfig> loaded;
    try {
      loaded.emplace(loadDeployment(file.string()));
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const DeploymentConfig& d = *loaded;
    EXPECT_EQ(d.path, file.string());
    // The files it names exist and are themselves valid.
    const RobotConfig master = loadRobotConfig(d.master_robot_file);
    const RobotConfig slave = loadRobotConfig(d.slave_robot_file);
    EXPECT_EQ(master.model.jointCount(), 7);
    EXPECT_EQ(slave.model.jointCount(), 6);
    const ik::MasterIkParams master_ik = loadMasterIkParams(d.master.constraints_file);
    EXPECT_NO_THROW({ ik::MasterIk solver(master.model, master_ik); });
    EXPECT_NO_THROW({ ik::SlaveIk solver(slave.model, d.slave.ik); });
    EXPECT_TRUE(isRotation(d.mapper.mapping.slave_base_R_master_base));
    // Safety settings a deployment must keep sane.
    EXPECT_GT(d.slave.command_timeout.count(), 0);
    EXPECT_GT(d.slave.max_resume_jump_m, 0.0);
    EXPECT_LE(d.slave.max_resume_jump_m, 0.05);
    // The transport section, read by the station layer.
    const transport::TransportConfig transport = process::readTransportConfig(d);
    EXPECT_TRUE(std::filesystem::is_regular_file(transport.profiles_file)) << transport.profiles_file;
    EXPECT_FALSE(transport.topic_prefix.empty());
  }
}

TEST(DeploymentConfig, LocalDeploymentValues) {
  const DeploymentConfig d = loadDeployment(kSourceDir + "/config/deployments/local.yaml");
  // Paths are resolved against the deployment file's folder.
  EXPECT_EQ(std::filesystem::path(d.slave_robot_file),
            (std::filesystem::path(kSourceDir) / "config/robots/titan.yaml").lexically_normal());
  EXPECT_EQ(std::filesystem::path(d.master.constraints_file),
            (std::filesystem::path(kSourceDir) / "config/master/wam_constraints.yaml").lexically_normal());
  // Each key lands in its field (values read back from the raw YAML, so edits of the file's
  // tuning do not break the test).
  const ConfigNode raw = ConfigNode::loadFile(kSourceDir + "/config/deployments/local.yaml");
  const ConfigNode slave = raw["slave_station"];
  EXPECT_EQ(ik::toString(d.slave.ik.method), slave["ik"]["method"].asString());
  EXPECT_DOUBLE_EQ(d.slave.ik.damping, slave["ik"]["damping"].asDouble());
  EXPECT_DOUBLE_EQ(d.slave.rate_hz, slave["rate_hz"].asDouble());
  EXPECT_DOUBLE_EQ(toSeconds(d.slave.command_timeout), slave["command_timeout_s"].asDouble());
  EXPECT_DOUBLE_EQ(d.slave.max_resume_jump_m, slave["max_resume_jump_m"].asDouble());
  EXPECT_DOUBLE_EQ(d.slave.time_constant_s, slave["time_constant_s"].asDouble());
  EXPECT_DOUBLE_EQ(d.master.rate_hz, raw["master_station"]["rate_hz"].asDouble());
  EXPECT_EQ(d.master.driver, raw["master_station"]["driver"].asString());
  EXPECT_DOUBLE_EQ(toSeconds(d.mapper.master_timeout), raw["mapper"]["master_timeout_s"].asDouble());
  EXPECT_DOUBLE_EQ(d.mapper.mapping.scale_translation, raw["mapper"]["scale_translation"].asDouble());
  EXPECT_EQ(d.master.driver == "replay", !d.master.replay_file.empty());
  // Keys the file leaves out keep the struct's defaults.
  EXPECT_DOUBLE_EQ(d.slave.ik.orientation_weight, ik::SlaveIkParams().orientation_weight);
  EXPECT_EQ(d.mapper.slave_name, MapperConfig().slave_name);
}

/// A deployment file in the test's temporary folder: local_open.yaml with `slave_lines` (each
/// indented two spaces) as its slave_station section's changes.
DeploymentConfig loadWithSlave(const std::string& name, const std::string& slave_lines) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "teleop_deployment_config_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (name + ".yaml");
  std::ofstream(file) << "base: " << kSourceDir << "/config/deployments/local_open.yaml\nslave_station:\n"
                      << slave_lines;
  return loadDeployment(file.string());
}

TEST(DeploymentConfig, SlaveSafetyAndSimulatedArmKeysAreRead) {
  const DeploymentConfig d = loadWithSlave("slave_keys",
                                           "  max_joint_divergence_rad: 0.02\n"
                                           "  divergence_fault_s: 0.1\n"
                                           "  breach_fault_count: 5\n"
                                           "  breach_fault_window_s: 30\n"
                                           "  sim_start_deg: [10, 40, -80, 45, 5, -20]\n"
                                           "  sim_jam_joint: 2\n"
                                           "  sim_jam_after_s: 1.5\n");
  EXPECT_DOUBLE_EQ(d.slave.max_joint_divergence_rad, 0.02);
  EXPECT_DOUBLE_EQ(toSeconds(d.slave.divergence_fault_time), 0.1);
  EXPECT_EQ(d.slave.breach_fault_count, 5);
  EXPECT_DOUBLE_EQ(toSeconds(d.slave.breach_fault_window), 30.0);
  ASSERT_EQ(d.slave.sim_start_q.size(), 6u);
  EXPECT_DOUBLE_EQ(d.slave.sim_start_q[0], 10.0 * M_PI / 180.0);
  EXPECT_DOUBLE_EQ(d.slave.sim_start_q[5], -20.0 * M_PI / 180.0);
  EXPECT_EQ(d.slave.sim_jam_joint, 2);
  EXPECT_DOUBLE_EQ(d.slave.sim_jam_after_s, 1.5);
  // Absent: the defaults, no simulated start pose, no jam.
  const DeploymentConfig plain = loadDeployment(kSourceDir + "/config/deployments/local_open.yaml");
  EXPECT_TRUE(plain.slave.sim_start_q.empty());
  EXPECT_EQ(plain.slave.sim_jam_joint, 0);
  EXPECT_DOUBLE_EQ(plain.slave.max_joint_divergence_rad, SlaveStationConfig().max_joint_divergence_rad);
  EXPECT_EQ(plain.slave.breach_fault_count, SlaveStationConfig().breach_fault_count);
}

TEST(DeploymentConfig, NoDeploymentCanSwitchTheSlaveBoundsOff) {
  // The values of issue 20 that switched every bound off without a word, and others like them:
  // each is refused at load, naming the key.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"workspace_min_m", "[-1e308, -1e308, -1e308]"},
      {"workspace_max_m", "[1e308, 1e308, 1e308]"},
      {"max_resume_angle_rad", "3.2"},
      {"max_resume_jump_m", "1"},
      {"max_ee_speed_m_s", "10"},
      {"max_ee_angular_speed_rad_s", "100"},
      {"ee_burst_s", "10"},
      {"max_tracking_error_m", "10"},
      {"command_timeout_s", "10"},
      {"max_joint_divergence_rad", "3"},
      {"breach_fault_count", "1000"},
      {"sim_start_deg", "[1e6, 0, 0, 0, 0, 0]"},
  };
  for (const auto& [key, value] : cases) {
    SCOPED_TRACE(key + ": " + value);
    try {
      (void)loadWithSlave("loose_" + key, "  " + key + ": " + value + "\n");
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("key 'slave_station." + key), std::string::npos) << e.what();
    }
  }
}

TEST(DeploymentConfig, ShippedDeploymentsKeepTheSlaveBoundsNearTheirDefaults) {
  // The slave warns at start-up for a bound set much looser than its default
  // (slave::looseBoundWarnings); none of the shipped deployments does.
  for (const auto& file : yamlFilesIn(kSourceDir + "/config/deployments")) {
    SCOPED_TRACE(file.string());
    const std::vector<std::string> warnings = slave::looseBoundWarnings(loadDeployment(file.string()).slave);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
  }
}

TEST(DeploymentConfig, EveryShippedScenarioLoads) {
  const auto files = yamlFilesIn(kSourceDir + "/config/scenarios");
  ASSERT_GE(files.size(), 9u);
  const ik::MasterIkParams constraints =
      loadMasterIkParams(kSourceDir + "/config/master/wam_constraints.yaml");
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    ScenarioConfig s;
    try {
      s = loadScenario(file.string());
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(s.name, file.stem().string()) << "the scenario is named after its file";
    EXPECT_FALSE(s.trajectory.empty());
    EXPECT_GT(s.totalDuration(), s.motionDuration());
    for (const TrajectorySegment& segment : s.trajectory) EXPECT_LE(segment.velocity_base.norm(), 0.5);
    // Its slave overrides apply over the deployment defaults, as teleop-slave does.
    if (s.slave_ik) {
      EXPECT_NO_THROW(applySlaveIkOverrides(*s.slave_ik, SlaveStationConfig().ik));
    }
    EXPECT_NO_THROW(applyScenario(s, constraints).validate());
  }
}

TEST(DeploymentConfig, ShippedConstraintsFileHoldsTheStructDefaults) {
  // The file says "The values below are the struct's defaults".
  const ik::MasterIkParams file = loadMasterIkParams(kSourceDir + "/config/master/wam_constraints.yaml");
  const ik::MasterIkParams defaults;
  EXPECT_EQ(file.law, defaults.law);
  EXPECT_DOUBLE_EQ(file.alpha, defaults.alpha);
  EXPECT_DOUBLE_EQ(file.position_gain, defaults.position_gain);
  EXPECT_DOUBLE_EQ(file.orientation_gain, defaults.orientation_gain);
  EXPECT_EQ(file.substeps, defaults.substeps);
  EXPECT_DOUBLE_EQ(file.damping, defaults.damping);
  EXPECT_DOUBLE_EQ(file.constraint_weight, defaults.constraint_weight);
  EXPECT_DOUBLE_EQ(file.velocity_limit_scale, defaults.velocity_limit_scale);
  EXPECT_DOUBLE_EQ(file.max_ee_speed, defaults.max_ee_speed);
  EXPECT_EQ(file.activation, defaults.activation);
  EXPECT_DOUBLE_EQ(file.obstacle.correction_limit, defaults.obstacle.correction_limit);
  EXPECT_DOUBLE_EQ(file.joint_volume.correction_limit, defaults.joint_volume.correction_limit);
  EXPECT_NEAR(file.joint_limit.correction_limit, defaults.joint_limit.correction_limit, 1e-15);
  EXPECT_DOUBLE_EQ(file.position_tolerance, defaults.position_tolerance);
  EXPECT_DOUBLE_EQ(file.orientation_tolerance, defaults.orientation_tolerance);
  EXPECT_EQ(file.joint_limit.enabled, defaults.joint_limit.enabled);
  EXPECT_EQ(file.joint_limit.joint_index, defaults.joint_limit.joint_index);
  EXPECT_EQ(file.joint_limit.side, defaults.joint_limit.side);
  EXPECT_NEAR(file.joint_limit.limit, defaults.joint_limit.limit, 1e-15);  // degrees in the file
  EXPECT_NEAR(file.joint_limit.threshold, defaults.joint_limit.threshold, 1e-15);
  EXPECT_NEAR(file.joint_limit.activation_margin, defaults.joint_limit.activation_margin, 1e-15);
  EXPECT_NEAR(file.joint_limit.release_margin, defaults.joint_limit.release_margin, 1e-15);
  EXPECT_DOUBLE_EQ(file.joint_limit.gain, defaults.joint_limit.gain);
  EXPECT_EQ(file.obstacle.enabled, defaults.obstacle.enabled);
  EXPECT_EQ(file.obstacle.centre_base, defaults.obstacle.centre_base);
  EXPECT_DOUBLE_EQ(file.obstacle.radius, defaults.obstacle.radius);
  EXPECT_EQ(file.obstacle.line_frame, defaults.obstacle.line_frame);
  EXPECT_DOUBLE_EQ(file.obstacle.point_distance, defaults.obstacle.point_distance);
  EXPECT_DOUBLE_EQ(file.obstacle.activation_margin, defaults.obstacle.activation_margin);
  EXPECT_DOUBLE_EQ(file.obstacle.release_margin, defaults.obstacle.release_margin);
  EXPECT_DOUBLE_EQ(file.obstacle.gain, defaults.obstacle.gain);
  EXPECT_EQ(file.joint_volume.enabled, defaults.joint_volume.enabled);
  EXPECT_EQ(file.joint_volume.frame, defaults.joint_volume.frame);
  EXPECT_DOUBLE_EQ(file.joint_volume.radius, defaults.joint_volume.radius);
  EXPECT_DOUBLE_EQ(file.joint_volume.activation_margin, defaults.joint_volume.activation_margin);
  EXPECT_DOUBLE_EQ(file.joint_volume.release_margin, defaults.joint_volume.release_margin);
  EXPECT_DOUBLE_EQ(file.joint_volume.gain, defaults.joint_volume.gain);
}

// ---------------------------------------------------------------------------------------------
// Bad files: the file name's prefix says which loader reads it.

/// Loads a file the way the processes do; throws what they would see.
void loadAsTheProcessesDo(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  if (name.rfind("deployment_", 0) == 0) {
    const DeploymentConfig d = loadDeployment(file.string());
    (void)process::readTransportConfig(d);
  } else if (name.rfind("scenario_", 0) == 0) {
    const ScenarioConfig s = loadScenario(file.string());
    if (s.slave_ik) (void)applySlaveIkOverrides(*s.slave_ik, SlaveStationConfig().ik);
  } else if (name.rfind("constraints_", 0) == 0) {
    (void)loadMasterIkParams(file.string());
  } else {
    FAIL() << name << ": name must start with deployment_, scenario_ or constraints_";
  }
}

TEST(DeploymentConfig, EveryBadFileGivesItsExpectedError) {
  int files = 0;
  for (const auto& file : yamlFilesIn(kSourceDir + "/tests/data/bad_deployments")) {
    ++files;
    const std::string expected = test::expectedError(file);
    ASSERT_FALSE(expected.empty()) << file << " has no '# expect:' first line";
    try {
      loadAsTheProcessesDo(file);
      ADD_FAILURE() << file << " loaded without error";
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(expected), std::string::npos)
          << "file " << file << "\n  got: " << message << "\n  expected to contain: " << expected;
      // Every message names the file it is about and fits on one line.
      EXPECT_NE(message.find(file.filename().string()), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << "error must be one line: " << message;
    }
  }
  EXPECT_GE(files, 40);
}

TEST(DeploymentConfig, TheKinematicScenariosNameTheirSlaveDriver) {
  // The seed's Titan runs were a kinematic simulation: these scenarios say so themselves, so that
  // teleop-launch --scenario on any deployment runs them as intended.
  for (const char* name : {"titan_kinematic_lambda35", "titan_kinematic_lambdasq35", "titan_kinematic_plus_z",
                           "titan_kinematic_xz", "titan_kinematic_jvlc_plus_x"}) {
    const ScenarioConfig s = loadScenario(kSourceDir + "/config/scenarios/" + name + ".yaml");
    ASSERT_TRUE(s.slave_driver.has_value()) << name;
    EXPECT_EQ(*s.slave_driver, "kinematic") << name;
  }
  EXPECT_FALSE(loadScenario(kSourceDir + "/config/scenarios/demo.yaml").slave_driver.has_value());
}

TEST(DeploymentConfig, TheChapter6ScenariosStartTheTitanWhereTheirSearchChose) {
  // One Titan start for every chapter 6 run (tools/ch6_slave_start_search.py), in radians; the
  // demo keeps the deployment's (the robot file's initial pose).
  const ScenarioConfig reference = loadScenario(kSourceDir + "/config/scenarios/titan_kinematic_lambda35.yaml");
  ASSERT_TRUE(reference.slave_start_q.has_value());
  ASSERT_EQ(reference.slave_start_q->size(), 6u);
  EXPECT_NEAR((*reference.slave_start_q)[1], 60.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR((*reference.slave_start_q)[2], -120.0 * M_PI / 180.0, 1e-12);
  for (const char* name : {"jla_plus_y", "obstacle_plus_y", "jvlc_plus_x", "titan_dls_xz", "titan_kinematic_xz"}) {
    const ScenarioConfig s = loadScenario(kSourceDir + "/config/scenarios/" + name + ".yaml");
    ASSERT_TRUE(s.slave_start_q.has_value()) << name;
    EXPECT_EQ(*s.slave_start_q, *reference.slave_start_q) << name;
  }
  EXPECT_FALSE(loadScenario(kSourceDir + "/config/scenarios/demo.yaml").slave_start_q.has_value());
  // Checked against the slave robot (as the slave station does before its driver starts): within
  // the limits it is the start; a joint beyond them is refused naming the scenario's key.
  const RobotConfig titan = loadRobotConfig(kSourceDir + "/config/robots/titan.yaml");
  const std::optional<kin::JointVector> start = slaveStartOf(reference, titan);
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR((*start)[3], 75.0 * M_PI / 180.0, 1e-12);
  EXPECT_FALSE(slaveStartOf(loadScenario(kSourceDir + "/config/scenarios/demo.yaml"), titan).has_value());
  const std::string beyond =
      "name: x\ntime_step_s: 0.01\nslave_start_deg: [0, 60, -120, 75, 0, 500]\n"
      "trajectory:\n  - {velocity_m_s: [0, 0, 0.01], duration_s: 1}\nconstraint: none\n";
  try {
    (void)slaveStartOf(readScenario(ConfigNode::loadString(beyond, "beyond.yaml")), titan);
    ADD_FAILURE() << "a Titan start beyond its limits was taken";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("beyond.yaml:3"), std::string::npos) << message;
    EXPECT_NE(message.find("joint 6"), std::string::npos) << message;
  }
  // A start of the wrong length is refused at load, naming the file, line and key.
  const std::string text =
      "name: x\ntime_step_s: 0.01\nslave_start_deg: [0, 60, -120]\n"
      "trajectory:\n  - {velocity_m_s: [0, 0, 0.01], duration_s: 1}\nconstraint: none\n";
  try {
    (void)readScenario(ConfigNode::loadString(text, "short_start.yaml"));
    ADD_FAILURE() << "a 3-joint Titan start loaded";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("short_start.yaml:3"), std::string::npos) << message;
    EXPECT_NE(message.find("slave_start_deg"), std::string::npos) << message;
  }
}

TEST(DeploymentConfig, MissingFileNamesThePath) {
  EXPECT_THROW(loadDeployment("/nonexistent/deployment.yaml"), ConfigError);
  EXPECT_THROW(loadScenario("/nonexistent/scenario.yaml"), ConfigError);
  EXPECT_THROW(loadMasterIkParams("/nonexistent/constraints.yaml"), ConfigError);
  try {
    loadScenario("/nonexistent/scenario.yaml");
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scenario.yaml"), std::string::npos) << e.what();
  }
}

TEST(DeploymentConfig, ResolvePath) {
  EXPECT_EQ(resolvePath("/a/b/deployment.yaml", "../robots/titan.yaml"), "/a/robots/titan.yaml");
  EXPECT_EQ(resolvePath("/a/b/deployment.yaml", "titan.yaml"), "/a/b/titan.yaml");
  EXPECT_EQ(resolvePath("/a/b/deployment.yaml", "/etc/titan.yaml"), "/etc/titan.yaml");
  EXPECT_EQ(resolvePath("deployment.yaml", "titan.yaml"), "titan.yaml");
}

// ---------------------------------------------------------------------------------------------
// Mapping and slave IK sections

/// The mapping keys of a mapper section given as text.
mapping::MappingParams mappingOf(const ConfigNode& mapper) {
  return readMappingParams(ParameterReader(mapper, "deployment", "mapper"));
}

TEST(MappingConfig, IndexRollPitchYawAndMatrixAgree) {
  // Yaw 90 deg about z: the master's x axis is the slave's y axis (R maps master to slave base).
  const ConfigNode rpy = ConfigNode::loadString("index_rpy_deg: [0, 0, 90]\n", "rpy.yaml");
  const ConfigNode matrix =
      ConfigNode::loadString("index_rotation: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]\n", "matrix.yaml");
  const Eigen::Matrix3d r_rpy = mappingOf(rpy).slave_base_R_master_base;
  const Eigen::Matrix3d r_matrix = mappingOf(matrix).slave_base_R_master_base;
  EXPECT_LT((r_rpy * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((r_rpy - r_matrix).cwiseAbs().maxCoeff(), 1e-15);
  // Fixed axes: R = Rz(yaw) Ry(pitch) Rx(roll).
  const ConfigNode combined = ConfigNode::loadString("index_rpy_deg: [30, -45, 120]\n", "c.yaml");
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(120 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-45 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LT((mappingOf(combined).slave_base_R_master_base - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(MappingConfig, DefaultsWhenKeysAreMissing) {
  const mapping::MappingParams p = mappingOf(ConfigNode::loadString("slave_name: slave\n", "m.yaml"));
  EXPECT_DOUBLE_EQ(p.scale_translation, mapping::MappingParams().scale_translation);
  EXPECT_TRUE(p.slave_base_R_master_base.isApprox(Eigen::Matrix3d::Identity()));
}

TEST(SlaveIkConfig, MissingKeysKeepTheGivenDefaults) {
  ik::SlaveIkParams defaults;
  defaults.method = ik::SlaveIkMethod::kAdaptiveDamping;
  defaults.max_damping = 0.07;
  defaults.max_iterations = 17;
  const ik::SlaveIkParams p =
      readSlaveIkParams(ConfigNode::loadString("damping: 0.2\n", "ik.yaml"), defaults);
  EXPECT_EQ(p.method, ik::SlaveIkMethod::kAdaptiveDamping);
  EXPECT_DOUBLE_EQ(p.max_damping, 0.07);
  EXPECT_EQ(p.max_iterations, 17);
  EXPECT_DOUBLE_EQ(p.damping, 0.2);
  for (const char* method : {"pinv", "dls", "transpose", "adaptive_dls"}) {
    const ik::SlaveIkParams q =
        readSlaveIkParams(ConfigNode::loadString(std::string("method: ") + method + "\n", "ik.yaml"));
    EXPECT_STREQ(ik::toString(q.method), method);
  }
}

// ---------------------------------------------------------------------------------------------
// Scenario trajectory

ScenarioConfig threeSegments() {
  ScenarioConfig s;
  s.start_delay_s = 0.5;
  s.settle_s = 1.5;
  s.trajectory = {{Eigen::Vector3d(0.05, 0.0, 0.0), 2.0},
                  {Eigen::Vector3d(0.0, -0.02, 0.04), 1.0},
                  {Eigen::Vector3d(0.0, 0.0, 0.0), 0.5},  // a pause
                  {Eigen::Vector3d(-0.01, 0.01, 0.0), 3.0}};
  return s;
}

TEST(ScenarioConfig, DurationsAddUp) {
  const ScenarioConfig s = threeSegments();
  EXPECT_DOUBLE_EQ(s.motionDuration(), 6.5);
  EXPECT_DOUBLE_EQ(s.totalDuration(), 0.5 + 6.5 + 1.5);
}

TEST(ScenarioConfig, DisplacementAtKnownTimes) {
  const ScenarioConfig s = threeSegments();
  auto near = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < 1e-15; };
  EXPECT_TRUE(near(s.displacementAt(-1.0), Eigen::Vector3d::Zero()));
  EXPECT_TRUE(near(s.displacementAt(0.0), Eigen::Vector3d::Zero()));
  EXPECT_TRUE(near(s.displacementAt(0.5), Eigen::Vector3d::Zero()));  // still in the start delay
  EXPECT_TRUE(near(s.displacementAt(1.5), {0.05, 0.0, 0.0}));         // 1 s into segment 1
  EXPECT_TRUE(near(s.displacementAt(2.5), {0.10, 0.0, 0.0}));         // end of segment 1
  EXPECT_TRUE(near(s.displacementAt(3.0), {0.10, -0.01, 0.02}));      // half of segment 2
  EXPECT_TRUE(near(s.displacementAt(3.5), {0.10, -0.02, 0.04}));      // end of segment 2
  EXPECT_TRUE(near(s.displacementAt(3.8), {0.10, -0.02, 0.04}));      // pause
  EXPECT_TRUE(near(s.displacementAt(5.0), {0.09, -0.01, 0.04}));      // 1 s into segment 4
  const Eigen::Vector3d end(0.07, 0.01, 0.04);
  EXPECT_TRUE(near(s.displacementAt(7.0), end));
  EXPECT_TRUE(near(s.displacementAt(s.totalDuration()), end));  // held through the settle time
  EXPECT_TRUE(near(s.displacementAt(1e6), end));
}

TEST(ScenarioConfig, DisplacementIsTheIntegralOfTheSegmentVelocity) {
  // Property: continuous, and its finite-difference derivative is the active segment's velocity.
  const ScenarioConfig s = threeSegments();
  const double h = 1e-4;
  Eigen::Vector3d integral = Eigen::Vector3d::Zero();
  double segment_start = s.start_delay_s;
  for (const TrajectorySegment& segment : s.trajectory) {
    for (double t = segment_start + h; t < segment_start + segment.duration_s - h; t += 0.01) {
      const Eigen::Vector3d rate = (s.displacementAt(t + h) - s.displacementAt(t - h)) / (2 * h);
      EXPECT_LT((rate - segment.velocity_base).norm(), 1e-9) << "t " << t;
    }
    integral += segment.velocity_base * segment.duration_s;
    segment_start += segment.duration_s;
    EXPECT_LT((s.displacementAt(segment_start) - integral).norm(), 1e-12);
  }
  double max_speed = 0.0;
  for (const TrajectorySegment& segment : s.trajectory)
    max_speed = std::max(max_speed, segment.velocity_base.norm());
  for (double t = 0.0; t < s.totalDuration(); t += 0.001) {
    EXPECT_LE((s.displacementAt(t + 0.001) - s.displacementAt(t)).norm(), 0.001 * max_speed + 1e-12)
        << "t " << t;
  }
}

TEST(ScenarioConfig, ShippedDemoIsAClosedBox) {
  const ScenarioConfig s = loadScenario(kSourceDir + "/config/scenarios/demo.yaml");
  ASSERT_EQ(s.trajectory.size(), 4u);
  EXPECT_EQ(s.constraint, ik::MasterConstraint::kJointVolume);
  double total = s.start_delay_s + s.settle_s;
  for (const TrajectorySegment& segment : s.trajectory) total += segment.duration_s;
  EXPECT_DOUBLE_EQ(s.totalDuration(), total);
  // The path returns to where it started; halfway it is at the far corner.
  EXPECT_LT(s.displacementAt(s.totalDuration()).norm(), 1e-12);
  const double corner = s.start_delay_s + s.trajectory[0].duration_s + s.trajectory[1].duration_s;
  const Eigen::Vector3d expected_corner = s.trajectory[0].velocity_base * s.trajectory[0].duration_s +
                                          s.trajectory[1].velocity_base * s.trajectory[1].duration_s;
  EXPECT_LT((s.displacementAt(corner) - expected_corner).norm(), 1e-12);
  EXPECT_GT(expected_corner.norm(), 0.05);
}

TEST(ScenarioConfig, ApplyScenarioEnablesExactlyOneConstraint) {
  ik::MasterIkParams all_on;
  all_on.joint_limit.enabled = true;
  all_on.obstacle.enabled = true;
  all_on.joint_volume.enabled = true;
  all_on.alpha = 0.7;
  const ik::MasterIkParams all_off;
  for (const ik::MasterConstraint c : {ik::MasterConstraint::kNone, ik::MasterConstraint::kJointLimit,
                                       ik::MasterConstraint::kObstacle, ik::MasterConstraint::kJointVolume}) {
    ScenarioConfig s = threeSegments();
    s.constraint = c;
    for (const ik::MasterIkParams& input : {all_on, all_off}) {
      const ik::MasterIkParams p = applyScenario(s, input);
      EXPECT_EQ(p.joint_limit.enabled, c == ik::MasterConstraint::kJointLimit) << ik::toString(c);
      EXPECT_EQ(p.obstacle.enabled, c == ik::MasterConstraint::kObstacle) << ik::toString(c);
      EXPECT_EQ(p.joint_volume.enabled, c == ik::MasterConstraint::kJointVolume) << ik::toString(c);
      EXPECT_DOUBLE_EQ(p.alpha, input.alpha);  // everything else is the constraint file's
      EXPECT_EQ(p.law, input.law);
    }
  }
}

TEST(ScenarioConfig, ApplyScenarioTakesTheScenarioLaw) {
  ScenarioConfig s = threeSegments();
  ik::MasterIkParams params;
  params.law = ik::MasterIkLaw::kJacobianTranspose;
  EXPECT_EQ(applyScenario(s, params).law, ik::MasterIkLaw::kJacobianTranspose);
  s.master_law = ik::MasterIkLaw::kDampedLeastSquares;
  EXPECT_EQ(applyScenario(s, params).law, ik::MasterIkLaw::kDampedLeastSquares);
}

TEST(ScenarioConfig, ShippedScenarioConstraintsMatchTheirNames) {
  for (const auto& file : yamlFilesIn(kSourceDir + "/config/scenarios")) {
    const ScenarioConfig s = loadScenario(file.string());
    const std::string name = file.stem().string();
    if (name.rfind("jla_", 0) == 0) {
      EXPECT_EQ(s.constraint, ik::MasterConstraint::kJointLimit) << name;
    }
    if (name.rfind("obstacle_", 0) == 0) {
      EXPECT_EQ(s.constraint, ik::MasterConstraint::kObstacle) << name;
    }
    if (name.rfind("jvlc_", 0) == 0) {
      EXPECT_EQ(s.constraint, ik::MasterConstraint::kJointVolume) << name;
    }
  }
}

// ros2_mirror.namespace and teleop-ros2-mirror --namespace: ROS 2's namespace rules.
TEST(DeploymentConfig, RosNamespaces) {
  EXPECT_EQ(rosNamespace("teleop"), std::optional<std::string>("teleop"));
  EXPECT_EQ(rosNamespace("/lab/teleop_2"), std::optional<std::string>("lab/teleop_2"));
  EXPECT_EQ(rosNamespace("/"), std::optional<std::string>(""));
  for (const char* bad : {"lab//teleop", "teleop/", "9lab", "lab/2x", "te-leop", "//", "a b"})
    EXPECT_FALSE(rosNamespace(bad).has_value()) << bad;
}

}  // namespace
}  // namespace teleop::config
