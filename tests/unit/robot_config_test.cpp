// Robot file loading: the shipped robots load with the seed's tables, and every file in
// tests/data/bad_robots/ fails with the error its first line announces ("# expect: <text>").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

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

TEST(RobotConfig, MissingFileNamesThePath) {
  try {
    config::loadRobotConfig("/nonexistent/robot.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/robot.yaml: cannot open file");
  }
}

std::string expectedError(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string first_line;
  std::getline(in, first_line);
  const std::string marker = "# expect: ";
  return first_line.rfind(marker, 0) == 0 ? first_line.substr(marker.size()) : "";
}

TEST(RobotConfig, EveryBadFileGivesItsExpectedError) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSourceDir + "/tests/data/bad_robots")) {
    ++files;
    const std::string expected = expectedError(entry.path());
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

TEST(ConfigNode, OptionalValuesFallBackAndStillValidate) {
  const config::ConfigNode root = config::ConfigNode::loadString("rate_hz: 5000\nname: x\n", "inline.yaml");
  EXPECT_DOUBLE_EQ(root.getDouble("missing", 3.5, 0.0, 10.0), 3.5);
  EXPECT_THROW(root.getDouble("rate_hz", 100.0, 1.0, 1000.0), config::ConfigError);
  EXPECT_EQ(root.getString("name", "y"), "x");
  EXPECT_TRUE(root.getBool("flag", true));
}

}  // namespace
}  // namespace teleop
