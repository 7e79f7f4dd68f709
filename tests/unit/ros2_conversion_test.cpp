// The ROS 2 mirror's conversions (tools/teleop_ros2_mirror/ros2_conversion.hpp): ROS time, the
// quaternion order, diagnostics levels, and a TF tree that composes to the forward kinematics.
#include "ros2_conversion.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "teleop/config/robot_config.hpp"
#include "teleop/console/operator_console.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"

namespace teleop::ros2_mirror {
namespace {

Eigen::Isometry3d toIsometry(const geometry_msgs::msg::dds_::Transform_& t) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = Eigen::Vector3d(t.translation().x(), t.translation().y(), t.translation().z());
  m.linear() = Eigen::Quaterniond(t.rotation().w(), t.rotation().x(), t.rotation().y(), t.rotation().z())
                   .toRotationMatrix();
  return m;
}

TEST(Ros2Conversion, RosTimeSplitsIntoSecondsAndNanosecondsBelowOneSecond) {
  const ros_msg::Time t = rosTime(1798121749798552771LL);
  EXPECT_EQ(t.sec(), 1798121749);
  EXPECT_EQ(t.nanosec(), 798552771u);
  EXPECT_EQ(rosTime(-1).sec(), -1);
  EXPECT_EQ(rosTime(-1).nanosec(), 999999999u);
  EXPECT_EQ(rosTime(-2000000000LL).sec(), -2);
  EXPECT_EQ(rosTime(-2000000000LL).nanosec(), 0u);
  EXPECT_EQ(rosTime(0).sec(), 0);
}

TEST(Ros2Conversion, QuaternionsInRosOrder) {
  msg::CartesianCommand command;
  command.publish_time_ns(5);
  msg::Quaternion q;
  q.w(0.5);
  q.x(0.1);
  q.y(0.2);
  q.z(0.3);
  command.base_T_target().orientation(q);
  command.base_T_target().position().x(1.0);
  command.twist({1, 2, 3, 4, 5, 6});
  ros_msg::PoseStamped pose;
  toTargetPose(command, "titan_base", pose);
  EXPECT_EQ(pose.pose().orientation().x(), 0.1);
  EXPECT_EQ(pose.pose().orientation().y(), 0.2);
  EXPECT_EQ(pose.pose().orientation().z(), 0.3);
  EXPECT_EQ(pose.pose().orientation().w(), 0.5);
  EXPECT_EQ(pose.pose().position().x(), 1.0);
  EXPECT_EQ(pose.header().frame_id(), "titan_base");
  ros_msg::TwistStamped twist;
  toTargetTwist(command, "titan_base", twist);
  EXPECT_EQ(twist.twist().linear().z(), 3.0);
  EXPECT_EQ(twist.twist().angular().x(), 4.0);

  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  toPoseStamped(turned, 7, "wam_base", pose);
  EXPECT_NEAR(pose.pose().orientation().z(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(pose.pose().orientation().w(), std::sqrt(0.5), 1e-15);
}

TEST(Ros2Conversion, DiagnosticLevelsFollowTheStationState) {
  msg::StationStatus status;
  status.station_name("slave");
  const std::map<msg::StationState, int> levels = {{msg::STATION_IDLE, 0},
                                                   {msg::STATION_ENGAGED, 0},
                                                   {msg::STATION_HOLDING, 1},
                                                   {msg::STATION_ESTOPPED, 2},
                                                   {msg::STATION_FAULT, 2}};
  for (const auto& [state, level] : levels) {
    status.state(state);
    ros_msg::DiagnosticStatus out;
    toDiagnosticStatus(status, out);
    EXPECT_EQ(out.level(), level) << console::toString(state);
    EXPECT_EQ(out.name(), "teleop/slave");
    EXPECT_EQ(out.message(), console::toString(state));
  }
  status.message("stale measurement");
  status.received_count(42);
  ros_msg::DiagnosticStatus out;
  toDiagnosticStatus(status, out);
  EXPECT_EQ(out.message(), "fault: stale measurement");
  bool found = false;
  for (const auto& kv : out.values()) found = found || (kv.key() == "received" && kv.value() == "42");
  EXPECT_TRUE(found);
}

// The TF tree the mirror publishes (every fixed joint once, every revolute joint per sample)
// composes from each base to "<robot>_ee" to the forward kinematics of eq 3.1.
TEST(Ros2Conversion, TransformsComposeToTheForwardKinematics) {
  for (const char* file : {"/config/robots/wam.yaml", "/config/robots/titan.yaml"}) {
    const config::RobotConfig robot = config::loadRobotConfig(std::string(TELEOP_SOURCE_DIR) + file);
    const urdf::UrdfTree tree = urdf::describeUrdf(robot);
    ros_msg::TFMessage fixed, moving;
    appendStaticTransforms(tree, 0, fixed);
    std::mt19937 random(7);
    kin::ChainData chain(robot.model);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> q;
      kin::JointVector qv(robot.model.jointCount());
      for (int j = 0; j < robot.model.jointCount(); ++j) {
        const auto& limits = robot.model.limits(j);
        q.push_back(std::uniform_real_distribution<double>(limits.position_min, limits.position_max)(random));
        qv[j] = q.back();
      }
      ASSERT_TRUE(toMovingTransforms(tree, q, 0, moving));
      std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> parent_of;
      for (const auto* message : {&fixed, &moving})
        for (const auto& t : message->transforms())
          parent_of[t.child_frame_id()] = {t.header().frame_id(), toIsometry(t.transform())};
      Eigen::Isometry3d base_T_ee = Eigen::Isometry3d::Identity();
      for (std::string frame = tree.ee_link; frame != tree.base_link;) {
        ASSERT_TRUE(parent_of.count(frame)) << frame;
        base_T_ee = parent_of[frame].second * base_T_ee;
        frame = parent_of[frame].first;
      }
      kin::forwardKinematics(robot.model, qv, chain);
      EXPECT_TRUE(base_T_ee.isApprox(chain.base_T_ee(), 1e-12)) << file << " trial " << trial;
    }
    EXPECT_FALSE(toMovingTransforms(tree, std::vector<double>(2, 0.0), 0, moving));
  }
}

}  // namespace
}  // namespace teleop::ros2_mirror
