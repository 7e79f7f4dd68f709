// Message conversions: what the stations accept from the network. Pose round trips, rejection
// of non-finite values and non-unit quaternions, joint count and finiteness checks, Cartesian
// commands; rejected inputs leave the outputs untouched; no allocation once vectors are sized.
#include "teleop/station/message_conversions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "allocation_counter.hpp"

namespace teleop::station {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

kin::Transform randomPose(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  kin::Transform pose = kin::Transform::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * 2.0;
  return pose;
}

/// A pose no conversion would produce, to see that a rejected input leaves the output alone.
kin::Transform sentinelPose() {
  kin::Transform pose = kin::Transform::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(-7.0, 8.0, -9.0);
  return pose;
}

msg::Pose validPoseMessage() {
  msg::Pose m;
  toMessage(sentinelPose().inverse(), m);
  return m;
}

TEST(MessageConversions, PoseRoundTrip) {
  std::mt19937 rng(7);
  for (int i = 0; i < 500; ++i) {
    const kin::Transform pose = randomPose(rng);
    msg::Pose m;
    toMessage(pose, m);
    const Eigen::Vector4d wxyz(m.orientation().w(), m.orientation().x(), m.orientation().y(), m.orientation().z());
    EXPECT_NEAR(wxyz.norm(), 1.0, 1e-12);
    kin::Transform back = sentinelPose();
    ASSERT_TRUE(fromMessage(m, back));
    EXPECT_LT((back.matrix() - pose.matrix()).cwiseAbs().maxCoeff(), 1e-12) << "sample " << i;
    // What comes back is a rigid transform: orthonormal rotation, last row 0 0 0 1.
    const Eigen::Matrix3d r = back.linear();
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
    EXPECT_EQ(back.matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
  }
}

TEST(MessageConversions, BothQuaternionSignsGiveTheSameRotation) {
  msg::Pose m = validPoseMessage();
  kin::Transform a, b;
  ASSERT_TRUE(fromMessage(m, a));
  m.orientation().w(-m.orientation().w());
  m.orientation().x(-m.orientation().x());
  m.orientation().y(-m.orientation().y());
  m.orientation().z(-m.orientation().z());
  ASSERT_TRUE(fromMessage(m, b));
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(MessageConversions, NearlyUnitQuaternionIsAcceptedAndNormalised) {
  msg::Pose m = validPoseMessage();
  const double f = 1.0 + 5e-7;  // within the 1e-6 tolerance (rounding in transit)
  m.orientation().w(m.orientation().w() * f);
  m.orientation().x(m.orientation().x() * f);
  m.orientation().y(m.orientation().y() * f);
  m.orientation().z(m.orientation().z() * f);
  kin::Transform out;
  ASSERT_TRUE(fromMessage(m, out));
  const Eigen::Matrix3d r = out.linear();
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((out.matrix() - sentinelPose().inverse().matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

// Every way a pose can be corrupted, each component at a time; the output stays as it was.
TEST(MessageConversions, CorruptedPoseIsRejectedAndOutputUntouched) {
  using Setter = void (*)(msg::Pose&, double);
  const std::vector<Setter> setters = {
      [](msg::Pose& m, double v) { m.position().x(v); },    [](msg::Pose& m, double v) { m.position().y(v); },
      [](msg::Pose& m, double v) { m.position().z(v); },    [](msg::Pose& m, double v) { m.orientation().w(v); },
      [](msg::Pose& m, double v) { m.orientation().x(v); }, [](msg::Pose& m, double v) { m.orientation().y(v); },
      [](msg::Pose& m, double v) { m.orientation().z(v); },
  };
  for (size_t i = 0; i < setters.size(); ++i) {
    for (double bad : {kNaN, kInf, -kInf}) {
      msg::Pose m = validPoseMessage();
      setters[i](m, bad);
      kin::Transform out = sentinelPose();
      EXPECT_FALSE(fromMessage(m, out)) << "component " << i << " = " << bad;
      EXPECT_EQ(out.matrix(), sentinelPose().matrix());
    }
  }
}

TEST(MessageConversions, NonUnitQuaternionIsRejected) {
  for (double scale : {0.0, 0.5, 0.99, 1.0 + 2e-6, 1.01, 2.0, 1e6}) {
    msg::Pose m = validPoseMessage();
    m.orientation().w(m.orientation().w() * scale);
    m.orientation().x(m.orientation().x() * scale);
    m.orientation().y(m.orientation().y() * scale);
    m.orientation().z(m.orientation().z() * scale);
    kin::Transform out = sentinelPose();
    EXPECT_FALSE(fromMessage(m, out)) << "quaternion norm " << scale;
    EXPECT_EQ(out.matrix(), sentinelPose().matrix());
  }
  // A default-constructed message (all zeros) is not a pose.
  kin::Transform out = sentinelPose();
  EXPECT_FALSE(fromMessage(msg::Pose(), out));
  EXPECT_EQ(out.matrix(), sentinelPose().matrix());
}

kin::JointVector jointsOf(int n, double offset) {
  kin::JointVector q(n);
  for (int j = 0; j < n; ++j) q[j] = offset + 0.1 * j - 0.25;
  return q;
}

TEST(MessageConversions, JointRoundTripWithAndWithoutVelocity) {
  for (int n = 0; n <= kin::kMaxJoints; ++n) {
    const kin::JointVector q = jointsOf(n, 0.3);
    const kin::JointVector qdot = jointsOf(n, -1.0);
    msg::JointState m;
    toMessage(q, &qdot, m);
    ASSERT_EQ(m.position().size(), static_cast<size_t>(n));
    ASSERT_EQ(m.velocity().size(), static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
      EXPECT_EQ(m.position()[static_cast<size_t>(j)], q[j]);
      EXPECT_EQ(m.velocity()[static_cast<size_t>(j)], qdot[j]);
    }
    kin::JointVector back = jointsOf(3, 9.0);
    ASSERT_TRUE(jointsFromMessage(m, n, back));
    EXPECT_EQ(back, q);

    toMessage(q, nullptr, m);  // no velocity: the sequence is emptied, not left stale
    EXPECT_TRUE(m.velocity().empty());
    EXPECT_EQ(m.position().size(), static_cast<size_t>(n));
  }
}

TEST(MessageConversions, VelocityOfAnotherSizeIsDropped) {
  const kin::JointVector q = jointsOf(6, 0.0);
  const kin::JointVector qdot = jointsOf(5, 0.0);
  msg::JointState m;
  m.velocity().assign(6, 1.0);
  toMessage(q, &qdot, m);
  EXPECT_EQ(m.position().size(), 6u);
  EXPECT_TRUE(m.velocity().empty());
}

TEST(MessageConversions, WrongJointCountIsRejectedAndOutputUntouched) {
  const kin::JointVector sentinel = jointsOf(4, 5.0);
  for (int sent = 0; sent <= 13; ++sent) {
    msg::JointState m;
    m.position().assign(static_cast<size_t>(sent), 0.1);
    for (int expected : {6, 7}) {
      if (sent == expected) continue;
      kin::JointVector out = sentinel;
      EXPECT_FALSE(jointsFromMessage(m, expected, out)) << sent << " joints sent, " << expected << " expected";
      EXPECT_EQ(out, sentinel);
    }
  }
}

TEST(MessageConversions, ThirteenJointsAreRejectedAndOutputUntouched) {
  // One more than any JointVector can hold (and than the IDL bound, MAX_JOINTS = 12).
  msg::JointState m;
  m.position().assign(13, 0.2);
  const kin::JointVector sentinel = jointsOf(6, 1.0);
  for (int expected : {6, 7, kin::kMaxJoints}) {
    kin::JointVector out = sentinel;
    EXPECT_FALSE(jointsFromMessage(m, expected, out));
    EXPECT_EQ(out, sentinel);
  }
}

TEST(MessageConversions, NonFiniteJointIsRejectedAndOutputUntouched) {
  const kin::JointVector sentinel = jointsOf(6, 1.0);
  for (int bad_joint = 0; bad_joint < 6; ++bad_joint) {
    for (double bad : {kNaN, kInf, -kInf}) {
      msg::JointState m;
      toMessage(jointsOf(6, 0.0), nullptr, m);
      m.position()[static_cast<size_t>(bad_joint)] = bad;
      kin::JointVector out = sentinel;
      EXPECT_FALSE(jointsFromMessage(m, 6, out)) << "q" << bad_joint + 1 << " = " << bad;
      EXPECT_EQ(out, sentinel);
    }
  }
}

msg::CartesianCommand validCommand(const kin::Transform& pose, const kin::Twist& twist) {
  msg::CartesianCommand m;
  toMessage(pose, m.base_T_target());
  for (int i = 0; i < 6; ++i) m.twist()[static_cast<size_t>(i)] = twist[i];
  m.engaged(true);
  return m;
}

TEST(MessageConversions, CommandFromMessage) {
  std::mt19937 rng(11);
  for (int i = 0; i < 100; ++i) {
    const kin::Transform pose = randomPose(rng);
    const kin::Twist twist = kin::Twist::Random();
    const msg::CartesianCommand m = validCommand(pose, twist);
    kin::Transform out_pose = sentinelPose();
    kin::Twist out_twist = kin::Twist::Constant(42.0);
    ASSERT_TRUE(commandFromMessage(m, out_pose, out_twist));
    EXPECT_LT((out_pose.matrix() - pose.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(out_twist, twist);
  }
}

TEST(MessageConversions, BadCommandIsRejectedAndOutputsUntouched) {
  kin::Twist twist;
  twist << 0.01, -0.02, 0.03, 0.1, -0.2, 0.3;
  const msg::CartesianCommand good = validCommand(sentinelPose().inverse(), twist);
  std::vector<msg::CartesianCommand> bad;
  for (int i = 0; i < 6; ++i) {
    for (double value : {kNaN, kInf}) {
      msg::CartesianCommand m = good;
      m.twist()[static_cast<size_t>(i)] = value;
      bad.push_back(m);
    }
  }
  {
    msg::CartesianCommand m = good;
    m.base_T_target().position().y(kNaN);
    bad.push_back(m);
  }
  {
    msg::CartesianCommand m = good;
    m.base_T_target().orientation().w(m.base_T_target().orientation().w() + 0.1);  // not unit
    bad.push_back(m);
  }
  for (size_t i = 0; i < bad.size(); ++i) {
    kin::Transform out_pose = sentinelPose();
    kin::Twist out_twist = kin::Twist::Constant(42.0);
    EXPECT_FALSE(commandFromMessage(bad[i], out_pose, out_twist)) << "case " << i;
    EXPECT_EQ(out_pose.matrix(), sentinelPose().matrix()) << "case " << i;
    EXPECT_EQ(out_twist, kin::Twist::Constant(42.0)) << "case " << i;
  }
}

TEST(MessageConversions, NoAllocationOnceVectorsAreSized) {
  const kin::JointVector q = jointsOf(7, 0.0);
  const kin::JointVector qdot = jointsOf(7, 1.0);
  msg::JointState joint_msg;
  toMessage(q, &qdot, joint_msg);  // sizes the sequences once
  msg::CartesianCommand command = validCommand(sentinelPose(), kin::Twist::Zero());
  kin::JointVector q_out;
  kin::Transform pose_out = sentinelPose();
  kin::Twist twist_out;
  msg::Pose pose_msg;
  test::AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    toMessage(q, &qdot, joint_msg);
    ASSERT_TRUE(jointsFromMessage(joint_msg, 7, q_out));
    toMessage(pose_out, pose_msg);
    ASSERT_TRUE(commandFromMessage(command, pose_out, twist_out));
    ASSERT_TRUE(fromMessage(command.base_T_target(), pose_out));
  }
  EXPECT_EQ(scope.allocations(), 0);
}

}  // namespace
}  // namespace teleop::station
