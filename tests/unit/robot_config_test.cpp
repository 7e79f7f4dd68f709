// Robot file loading: the shipped robots load with the seed's tables, and every file in
// tests/data/bad_robots/ fails with the error its first line announces ("# expect: <text>").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "expected_error.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"

namespace teleop {
namespace {

const std::string kSourceDir = TELEOP_SOURCE_DIR;

TEST(RobotConfig, TitanMatchesTable32) {
  const config::RobotConfig titan = config::loadRobotConfig(kSourceDir + "/config/robots/titan.yaml");
  EXPECT_EQ(titan.model.name(), "titan");
  EXPECT_EQ(titan.model.jointCount(), 6);
  ASSERT_EQ(titan.model.rowCount(), 9);  // 1', 1, 2', 2, 3, 4, 5', 5, 6
  EXPECT_TRUE(titan.model.row(1).isFixed());
  EXPECT_TRUE(titan.model.row(3).isFixed());
  EXPECT_TRUE(titan.model.row(6).isFixed());
  EXPECT_DOUBLE_EQ(titan.model.row(6).theta_offset, -M_PI / 2);
  EXPECT_DOUBLE_EQ(titan.model.row(2).a, 0.843);
  EXPECT_DOUBLE_EQ(titan.model.row(8).d, 0.4168);
  EXPECT_EQ(titan.model.frameIndex("5'"), 7);
  EXPECT_EQ(titan.joint_names.size(), 6u);
  kin::ChainData data(titan.model);
  kin::forwardKinematics(titan.model, kin::JointVector::Zero(6), data);
  // Outstretched reach given in the text: 2 m.
  EXPECT_NEAR(data.base_T_ee().translation().x(), 1.99735, 1e-5);
}

TEST(RobotConfig, WamMatchesTable31) {
  const config::RobotConfig wam = config::loadRobotConfig(kSourceDir + "/config/robots/wam.yaml");
  EXPECT_EQ(wam.model.jointCount(), 7);
  EXPECT_EQ(wam.model.rowCount(), 7);
  EXPECT_DOUBLE_EQ(wam.model.row(2).d, 0.55);
  EXPECT_DOUBLE_EQ(wam.model.row(3).theta_offset, -M_PI / 2);
  EXPECT_DOUBLE_EQ(wam.model.row(4).theta_offset, -M_PI / 2);
  EXPECT_DOUBLE_EQ(wam.model.row(0).alpha, -M_PI / 2);
  for (int j = 0; j < 7; ++j) EXPECT_TRUE(wam.model.limits(j).contains(wam.initial_q[j]));
}

TEST(RobotConfig, ShippedRobotsDeclareAccelerationLimits) {
  for (const char* name : {"titan", "wam"}) {
    SCOPED_TRACE(name);
    const std::string path = kSourceDir + "/config/robots/" + name + ".yaml";
    const config::RobotConfig robot = config::loadRobotConfig(path);
    EXPECT_TRUE(robot.model.hasAccelerationLimits());
    // Each joint's value is the file's, in rad/s^2.
    const config::ConfigNode joints = config::ConfigNode::loadFile(path)["joints"];
    const std::vector<config::ConfigNode> entries = joints.elements();
    ASSERT_EQ(static_cast<int>(entries.size()), robot.model.jointCount());
    for (int j = 0; j < robot.model.jointCount(); ++j) {
      const double deg = entries[static_cast<std::size_t>(j)]["acceleration_max_deg_s2"].asDouble();
      EXPECT_DOUBLE_EQ(robot.model.accelerationMax()[j], deg * M_PI / 180.0) << j;
      // Reaching the velocity limit takes between 0.05 s and 1 s: plausible for either arm.
      const double to_full_speed_s = robot.model.limits(j).velocity_max / robot.model.limits(j).acceleration_max;
      EXPECT_GE(to_full_speed_s, 0.05) << j;
      EXPECT_LE(to_full_speed_s, 1.0) << j;
    }
  }
}

std::string planarRobot(const std::string& second_joint_extra) {
  return "name: planar\n"
         "dh:\n"
         "  - {frame: \"1\", a: 0.5, alpha: 0, d: 0, joint: 1}\n"
         "  - {frame: \"2\", a: 0.5, alpha: 0, d: 0, joint: 2}\n"
         "joints:\n"
         "  - {name: j1, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30, acceleration_max_deg_s2: 90}\n"
         "  - {name: j2, position_min_deg: -90, position_max_deg: 90, velocity_max_deg_s: 30" +
         second_joint_extra + "}\n"
         "initial_deg: [0, 0]\n";
}

TEST(RobotConfig, AnAccelerationLimitIsOptionalButNeverZeroOrNegative) {
  // A robot file may leave it out (a master arm nobody bounds): then the chain says it has none,
  // and the slave station refuses it (SetpointLimiter).
  const config::RobotConfig without =
      config::readRobotConfig(config::ConfigNode::loadString(planarRobot(""), "planar.yaml"));
  EXPECT_FALSE(without.model.hasAccelerationLimits());
  EXPECT_DOUBLE_EQ(without.model.accelerationMax()[0], M_PI / 2);
  EXPECT_EQ(without.model.accelerationMax()[1], 0.0);
  const config::RobotConfig with = config::readRobotConfig(
      config::ConfigNode::loadString(planarRobot(", acceleration_max_deg_s2: 180"), "planar.yaml"));
  EXPECT_TRUE(with.model.hasAccelerationLimits());
  EXPECT_DOUBLE_EQ(with.model.accelerationMax()[1], M_PI);
  for (const char* bad : {"0", "-90", ".nan", "1e9"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(config::readRobotConfig(config::ConfigNode::loadString(
                     planarRobot(std::string(", acceleration_max_deg_s2: ") + bad), "planar.yaml")),
                 config::ConfigError);
  }
}

TEST(RobotConfig, MissingFileNamesThePath) {
  try {
    config::loadRobotConfig("/nonexistent/robot.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/robot.yaml: cannot open file");
  }
}

TEST(RobotConfig, EveryBadFileGivesItsExpectedError) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSourceDir + "/tests/data/bad_robots")) {
    ++files;
    const std::string expected = test::expectedError(entry.path());
    ASSERT_FALSE(expected.empty()) << entry.path() << " has no '# expect:' first line";
    try {
      config::loadRobotConfig(entry.path().string());
      ADD_FAILURE() << entry.path() << " loaded without error";
    } catch (const config::ConfigError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(expected), std::string::npos) << "file " << entry.path() << "\n  got: " << message
                                                           << "\n  expected to contain: " << expected;
      EXPECT_EQ(message.rfind(entry.path().string() + ":", 0), 0u) << "names the file first: " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << "error must be one line: " << message;
    }
  }
  EXPECT_GE(files, 25);
}

TEST(ConfigNode, AnglesAcceptPiExpressions) {
  const config::ConfigNode root =
      config::ConfigNode::loadString("a: pi/2\nb: -pi/2\nc: 2*pi/3\nd: 0.25\ne: pi\nf: -0.5pi\n", "inline.yaml");
  EXPECT_DOUBLE_EQ(root["a"].asAngle(), M_PI / 2);
  EXPECT_DOUBLE_EQ(root["b"].asAngle(), -M_PI / 2);
  EXPECT_DOUBLE_EQ(root["c"].asAngle(), 2 * M_PI / 3);
  EXPECT_DOUBLE_EQ(root["d"].asAngle(), 0.25);
  EXPECT_DOUBLE_EQ(root["e"].asAngle(), M_PI);
  EXPECT_DOUBLE_EQ(root["f"].asAngle(), -0.5 * M_PI);
}

}  // namespace
}  // namespace teleop
