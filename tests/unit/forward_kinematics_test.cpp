// Forward kinematics of the shipped robots against the seed's closed-form expressions
// (section 3.1 for the WAM, section 3.2 for the Titan II) on random joint configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "allocation_counter.hpp"
#include "random_joints.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "test_robots.hpp"

namespace teleop::kin {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kConfigurations = 2000;
constexpr double kTolerance = 1e-12;  // [m] and [-]: closed forms are exact, only rounding differs

// Table 3.2 (Titan II), as the seed names them in its closed-form expressions.
constexpr double kTitanD1 = 0.19482, kTitanA1 = 0.1216, kTitanA2 = 0.843, kTitanD2 = 0.11557;
constexpr double kTitanA3 = 0.4826, kTitanA4 = 0.13335, kTitanD6 = 0.4168;
// Table 3.1 (WAM): a_3 = 0.045, d_3 = 0.55, a_4 = 0.4, d_5 = 0.1547.
constexpr double kWamA3 = 0.045, kWamD3 = 0.55, kWamA4 = 0.4, kWamD5 = 0.1547;

using test::randomJoints;

/// The seed's A_6^0 entries for the Titan (end of section 3.2), q = theta1..theta6.
/// Seed erratum: the printed s2 reads "- cos(t1) sin(t6) cos(t5)"; the product of Table 3.2's
/// matrices gives "+ cos(t1) sin(t6) cos(t5)" (the printed form is off by up to 2 on random
/// joints; see TitanPrintedS2IsAnErratum). Every other printed entry agrees with the table.
Eigen::Matrix4d titanClosedForm(const JointVector& q) {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);
  const double c6 = std::cos(q[5]), s6 = std::sin(q[5]);
  const double c234 = std::cos(q[1] + q[2] + q[3]), s234 = std::sin(q[1] + q[2] + q[3]);
  const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  // n
  t(0, 0) = c1 * c6 * s5 * c234 + s1 * c5 * c6 + c1 * s6 * s234;
  t(1, 0) = s1 * c6 * s5 * c234 - c1 * c5 * c6 + s1 * s6 * s234;
  t(2, 0) = s5 * c6 * s234 - s6 * c234;
  // s
  t(0, 1) = -c1 * s5 * s6 * c234 - s1 * s6 * c5 + c1 * c6 * s234;
  t(1, 1) = -s1 * s5 * s6 * c234 + c1 * s6 * c5 + s1 * c6 * s234;  // sign corrected, see above
  t(2, 1) = -s5 * s6 * s234 - c6 * c234;
  // a
  t(0, 2) = c1 * c5 * c234 - s1 * s5;
  t(1, 2) = s1 * c5 * c234 + c1 * s5;
  t(2, 2) = c5 * s234;
  // p
  t(0, 3) = kTitanD6 * (c1 * c5 * c234 - s1 * s5) + kTitanA4 * c1 * c234 + kTitanA3 * c1 * c23 +
            kTitanA2 * c1 * c2 + kTitanD2 * c1 * s2 + kTitanA1 * c1;
  t(1, 3) = kTitanD6 * (s1 * c5 * c234 + c1 * s5) + kTitanA4 * s1 * c234 + kTitanA3 * s1 * c23 +
            kTitanA2 * s1 * c2 + kTitanD2 * s1 * s2 + kTitanA1 * s1;
  t(2, 3) = kTitanD6 * s234 * c5 + kTitanA4 * s234 + kTitanA3 * s23 + kTitanA2 * s2 - kTitanD2 * c2 + kTitanD1;
  return t;
}

/// The seed's printed s2 for the Titan, kept only to show the erratum.
double titanPrintedS2(const JointVector& q) {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c5 = std::cos(q[4]), s5 = std::sin(q[4]);
  const double c6 = std::cos(q[5]), s6 = std::sin(q[5]);
  const double c234 = std::cos(q[1] + q[2] + q[3]), s234 = std::sin(q[1] + q[2] + q[3]);
  return -s1 * s5 * s6 * c234 - c1 * s6 * c5 + s1 * c6 * s234;
}

/// The seed's WAM px, py, pz (section 3.1), joint variables theta1..theta4 with Table 3.1's
/// offsets (theta4 - pi/2) already expanded, as in the printed T_4^3.
/// Seed erratum: the printed py has "(sin t1 cos t2 cos t3 + cos t1 cos t3) a_4 sin t4"; the
/// table gives "(sin t1 cos t2 cos t3 + cos t1 sin t3) a_4 sin t4", the same factor as in its
/// d_5 term. The printed px and pz agree with the table as they stand.
Eigen::Vector3d wamClosedFormPosition(const JointVector& q) {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c3 = std::cos(q[2]), s3 = std::sin(q[2]);
  const double c4 = std::cos(q[3]), s4 = std::sin(q[3]);
  const double x_arm = c1 * c2 * c3 - s1 * s3;
  const double y_arm = s1 * c2 * c3 + c1 * s3;
  Eigen::Vector3d p;
  p.x() = (x_arm * c4 - c1 * s2 * s4) * kWamD5 + x_arm * kWamA4 * s4 + c1 * s2 * kWamA4 * c4 +
          c1 * c2 * kWamA3 * c3 - s1 * kWamA3 * s3 + c1 * s2 * kWamD3;
  p.y() = (y_arm * c4 - s1 * s2 * s4) * kWamD5 + y_arm * kWamA4 * s4 /* corrected */ +
          s1 * s2 * kWamA4 * c4 + s1 * c2 * kWamA3 * c3 + c1 * kWamA3 * s3 + s1 * s2 * kWamD3;
  p.z() = (-s2 * c3 * c4 - c2 * s4) * kWamD5 - s2 * c3 * kWamA4 * s4 + c2 * kWamA4 * c4 - s2 * c3 * kWamA3 +
          c2 * kWamD3;
  return p;
}

TEST(ForwardKinematics, TitanMatchesSeedClosedFormPoseEntries) {
  const ChainModel& model = test::titan().model;
  ASSERT_EQ(model.jointCount(), 6);
  ChainData data(model);
  std::mt19937 rng(31);
  const char* names[3][4] = {{"n1", "s1", "a1", "px"}, {"n2", "s2", "a2", "py"}, {"n3", "s3", "a3", "pz"}};
  for (int trial = 0; trial < kConfigurations; ++trial) {
    const JointVector q = randomJoints(rng, 6);
    forwardKinematics(model, q, data);
    const Eigen::Matrix4d expected = titanClosedForm(q);
    const Eigen::Matrix4d actual = data.base_T_ee().matrix();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        ASSERT_NEAR(actual(r, c), expected(r, c), kTolerance) << names[r][c] << " at q = " << q.transpose();
  }
}

TEST(ForwardKinematics, TitanPrintedS2IsAnErratum) {
  // Documents the erratum: the printed entry is not the table's s2 for general joints.
  std::mt19937 rng(32);
  double largest = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = randomJoints(rng, 6);
    largest = std::max(largest, std::abs(titanPrintedS2(q) - titanClosedForm(q)(1, 1)));
  }
  EXPECT_GT(largest, 0.5);
}

TEST(ForwardKinematics, TitanAtZeroIsOutstretchedAlongX) {
  const ChainModel& model = test::titan().model;
  ChainData data(model);
  forwardKinematics(model, JointVector::Zero(6), data);
  const Eigen::Vector3d p = data.base_T_ee().translation();
  // Section 3.2: 2 m reach when outstretched; (1.997, 0, 0.079) m from Table 3.2's lengths.
  EXPECT_NEAR(p.x(), kTitanA1 + kTitanA2 + kTitanA3 + kTitanA4 + kTitanD6, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), kTitanD1 - kTitanD2, 1e-12);
  EXPECT_NEAR(p.x(), 1.997, 5e-4);
  EXPECT_NEAR(p.z(), 0.079, 5e-4);
}

TEST(ForwardKinematics, WamMatchesSeedClosedFormPosition) {
  const ChainModel& model = test::wam().model;
  ASSERT_EQ(model.jointCount(), 7);
  ChainData data(model);
  std::mt19937 rng(33);
  for (int trial = 0; trial < kConfigurations; ++trial) {
    const JointVector q = randomJoints(rng, 7);
    forwardKinematics(model, q, data);
    const Eigen::Vector3d expected = wamClosedFormPosition(q);
    const Eigen::Vector3d actual = data.base_T_ee().translation();
    ASSERT_NEAR(actual.x(), expected.x(), kTolerance) << "px at q = " << q.transpose();
    ASSERT_NEAR(actual.y(), expected.y(), kTolerance) << "py at q = " << q.transpose();
    ASSERT_NEAR(actual.z(), expected.z(), kTolerance) << "pz at q = " << q.transpose();
    // The gimbal joints 5-7 intersect at the EE: they do not move its position.
    JointVector q_wrist = q;
    q_wrist.tail<3>() = randomJoints(rng, 3);
    forwardKinematics(model, q_wrist, data);
    ASSERT_LT((data.base_T_ee().translation() - actual).norm(), kTolerance);
  }
}

TEST(ForwardKinematics, FramesAreRigidAndChained) {
  for (const config::RobotConfig* robot : {&test::titan(), &test::wam()}) {
    const ChainModel& model = robot->model;
    ChainData data(model);
    std::mt19937 rng(34);
    for (int trial = 0; trial < 200; ++trial) {
      const JointVector q = randomJoints(rng, model.jointCount());
      forwardKinematics(model, q, data);
      EXPECT_TRUE(data.base_T_frame[0].matrix().isIdentity(0.0));
      for (int k = 1; k < model.frameCount(); ++k) {
        const Transform& t = data.base_T_frame[static_cast<size_t>(k)];
        const Eigen::Matrix3d r = t.linear();
        EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
        EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
        // Each frame is its predecessor times its own D-H row (eq 3.1).
        const DhRow& row = model.row(k - 1);
        const double theta = row.theta_offset + (row.isFixed() ? 0.0 : q[row.joint]);
        const Transform expected =
            data.base_T_frame[static_cast<size_t>(k - 1)] * dhTransform(row.a, row.alpha, row.d, theta);
        EXPECT_LT((t.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-14);
      }
      // pointInBase is the frame's pose applied to the point.
      const Eigen::Vector3d point(0.1, -0.2, 0.3);
      const int frame = model.frameCount() / 2;
      const Transform& t = data.base_T_frame[static_cast<size_t>(frame)];
      EXPECT_LT((pointInBase(data, frame, point) - (t.linear() * point + t.translation())).norm(), 1e-15);
    }
  }
}

TEST(ForwardKinematics, DhTransformIsEq31) {
  std::mt19937 rng(35);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = u(rng), alpha = u(rng), d = u(rng), theta = u(rng);
    // Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha), built from Eigen's own primitives.
    Transform expected = Transform::Identity();
    expected.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()))
        .translate(Eigen::Vector3d(0.0, 0.0, d))
        .translate(Eigen::Vector3d(a, 0.0, 0.0))
        .rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
    EXPECT_LT((dhTransform(a, alpha, d, theta).matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(ForwardKinematics, DoesNotAllocate) {
  test::BothRobotsAtRandomJoints arms(36);
  double sink = 0.0;
  test::AllocationScope scope;
  for (int i = 0; i < 100; ++i) {
    forwardKinematics(arms.titan, arms.q_titan, arms.titan_data);
    forwardKinematics(arms.wam, arms.q_wam, arms.wam_data);
    sink += arms.titan_data.base_T_ee().translation().x() +
            pointInBase(arms.wam_data, 3, Eigen::Vector3d::UnitX()).y();
  }
  EXPECT_EQ(scope.allocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace teleop::kin
