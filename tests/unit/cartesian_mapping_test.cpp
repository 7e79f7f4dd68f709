// CSPM mapping step: eqs 4.2-4.3, indexing between the master and slave base frames, clutch.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "random_poses.hpp"
#include "teleop/kinematics/pose_error.hpp"
#include "teleop/mapping/cartesian_mapper.hpp"
#include "teleop/mapping/cspm_step.hpp"
#include "teleop/mapping/mapping_params.hpp"

namespace teleop::mapping {
namespace {

using kin::Transform;
using kin::Twist;

constexpr double kPi = 3.14159265358979323846;

struct Sample {
  Transform pose;
  double time;
};

using test::randomRotation;

/// A pose within 1 m of the origin on each axis.
Transform randomPose(std::mt19937& rng) { return test::randomPose(rng, 1.0); }

/// A smooth master EE path with irregular sample times. Its rotation relative to the first
/// sample stays below 2.5 rad, so the shortest rotation vector never flips.
std::vector<Sample> randomPath(std::mt19937& rng, int samples) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> period(0.005, 0.015);
  const Transform start = randomPose(rng);
  Eigen::Vector3d freq_p, freq_r, phase_p, phase_r, amp_p;
  for (int i = 0; i < 3; ++i) {
    freq_p[i] = 0.5 + 2.0 * std::abs(u(rng));
    freq_r[i] = 0.5 + 2.0 * std::abs(u(rng));
    phase_p[i] = kPi * u(rng);
    phase_r[i] = kPi * u(rng);
    amp_p[i] = 0.3 * u(rng);
  }
  std::vector<Sample> path;
  double time = 10.0 * std::abs(u(rng));
  for (int k = 0; k < samples; ++k) {
    Eigen::Vector3d dp, phi;
    for (int i = 0; i < 3; ++i) {
      dp[i] = amp_p[i] * (std::sin(freq_p[i] * time + phase_p[i]) - std::sin(phase_p[i]));
      phi[i] = 1.4 * std::sin(freq_r[i] * time + phase_r[i]);
    }
    if (k == 0) phi.setZero();
    Transform pose = start;
    pose.translation() += dp;
    const double angle = phi.norm();
    if (angle > 0.0) pose.linear() = Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix() * start.linear();
    path.push_back({pose, time});
    time += period(rng);
  }
  return path;
}

MappingParams randomParams(std::mt19937& rng) {
  std::uniform_real_distribution<double> translation(0.2, 5.0);
  std::uniform_real_distribution<double> rotation(0.2, 1.2);
  MappingParams params;
  params.scale_translation = translation(rng);
  params.scale_rotation = rotation(rng);
  params.slave_base_R_master_base = randomRotation(rng);
  return params;
}

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

bool outputFinite(const MappingOutput& out) {
  return out.slave_base_T_target.matrix().allFinite() && out.twist_slave_base.allFinite() &&
         std::isfinite(out.dt);
}

// ---------------------------------------------------------------------------------- parameters

void expectRejectedField(const MappingParams& params, const std::string& field) {
  try {
    validateMappingParams(params);
    ADD_FAILURE() << "accepted invalid " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
  EXPECT_THROW(CartesianMapper{params}, std::invalid_argument);
}

TEST(MappingParams, RejectsBadScalesNamingTheField) {
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    MappingParams p;
    p.scale_translation = bad;
    expectRejectedField(p, "scale_translation");
    p = MappingParams{};
    p.scale_rotation = bad;
    expectRejectedField(p, "scale_rotation");
  }
}

TEST(MappingParams, RejectsNonRotationIndexMatrix) {
  MappingParams p;
  p.slave_base_R_master_base(1, 2) = std::nan("");
  expectRejectedField(p, "slave_base_R_master_base");
  p.slave_base_R_master_base = 1.1 * Eigen::Matrix3d::Identity();
  expectRejectedField(p, "slave_base_R_master_base");
  p.slave_base_R_master_base = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();  // a reflection
  expectRejectedField(p, "slave_base_R_master_base");
}

TEST(MappingParams, AcceptsRoundedRotationAndDefaults) {
  EXPECT_NO_THROW(validateMappingParams(MappingParams{}));
  MappingParams p;
  const double c = 0.7071068;  // cos 45 deg to 7 digits
  p.slave_base_R_master_base << c, -c, 0, c, c, 0, 0, 0, 1;
  EXPECT_NO_THROW(validateMappingParams(p));
  const CartesianMapper mapper(p);
  const Eigen::Matrix3d& stored = mapper.params().slave_base_R_master_base;
  EXPECT_LT(maxAbs(stored.transpose() * stored - Eigen::Matrix3d::Identity()), 1e-14);
}

TEST(MappingParams, RollPitchYawIsFixedAxisXYZ) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const double r = u(rng), p = u(rng), y = u(rng);
    Eigen::Matrix3d rx, ry, rz;
    rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
    ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
    rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
    EXPECT_LT(maxAbs(rotationFromRollPitchYaw(r, p, y) - rz * ry * rx), 1e-15);
  }
}

// ------------------------------------------------------------------------ pure CSPM functions

TEST(CspmStep, IdentityMappingReproducesTheMasterPath) {
  std::mt19937 rng(1);
  const std::vector<Sample> path = randomPath(rng, 300);
  const MappingParams params;
  for (const Sample& s : path) {
    // Slave anchored at the master's anchor pose: the target is the master pose itself.
    const Transform target = slaveTarget(path[0].pose, path[0].pose, s.pose, params);
    EXPECT_LT(maxAbs(target.matrix() - s.pose.matrix()), 1e-12);
  }
}

TEST(CspmStep, ScaledTwistIsEq43OfEq42) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const MappingParams params = randomParams(rng);
    const std::vector<Sample> path = randomPath(rng, 20);
    for (size_t k = 1; k < path.size(); ++k) {
      const double dt = path[k].time - path[k - 1].time;
      const Twist master = kin::twistBetween(path[k - 1].pose, path[k].pose, dt);
      const Twist slave = scaledTwist(path[k - 1].pose, path[k].pose, dt, params);
      const Eigen::Matrix3d& r = params.slave_base_R_master_base;
      // The linear velocity is the finite difference of positions (eq 4.2), rotated and scaled.
      const Eigen::Vector3d v = (path[k].pose.translation() - path[k - 1].pose.translation()) / dt;
      EXPECT_LT((slave.head<3>() - params.scale_translation * (r * v)).norm(), 1e-10);
      EXPECT_LT((slave.tail<3>() - params.scale_rotation * (r * master.tail<3>())).norm(), 1e-10);
      // Norms scale by C alone: the index rotation preserves lengths.
      EXPECT_NEAR(slave.head<3>().norm(), params.scale_translation * v.norm(), 1e-10);
      EXPECT_NEAR(slave.tail<3>().norm(), params.scale_rotation * master.tail<3>().norm(), 1e-10);
    }
  }
}

// Property: the slave target path is the master path rotated by the index rotation, scaled by
// C (translation by c_t, rotation angles by c_r) and anchored at the slave's engage pose.
TEST(CartesianMapper, TargetPathIsTheTransformedMasterPath) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    MappingParams params = randomParams(rng);
    if (trial % 4 == 0) params.scale_rotation = 1.0;
    const Eigen::Matrix3d& r = params.slave_base_R_master_base;
    const std::vector<Sample> path = randomPath(rng, 150);
    const Transform slave_anchor = randomPose(rng);
    CartesianMapper mapper(params);
    MappingOutput out;
    ASSERT_EQ(mapper.engage(path[0].pose, slave_anchor, path[0].time, out), MappingStatus::kEngaged);
    EXPECT_LT(maxAbs(out.slave_base_T_target.matrix() - slave_anchor.matrix()), 1e-15);

    std::vector<Transform> targets{out.slave_base_T_target};
    for (size_t k = 1; k < path.size(); ++k) {
      ASSERT_EQ(mapper.update(path[k].pose, path[k].time, out), MappingStatus::kEngaged);
      targets.push_back(out.slave_base_T_target);
    }
    const Transform& m0 = path[0].pose;
    for (size_t k = 0; k < path.size(); ++k) {
      const Transform& m = path[k].pose;
      const Transform& s = targets[k];
      const Eigen::Vector3d expected_p =
          slave_anchor.translation() + params.scale_translation * r * (m.translation() - m0.translation());
      EXPECT_LT((s.translation() - expected_p).norm(), 1e-12);

      // Orientation change since the anchor: same angle times c_r, axis rotated by R.
      const Eigen::AngleAxisd master_delta(Eigen::Matrix3d(m.linear() * m0.linear().transpose()));
      const Eigen::Matrix3d expected_delta =
          Eigen::AngleAxisd(params.scale_rotation * master_delta.angle(), r * master_delta.axis())
              .toRotationMatrix();
      const Eigen::Matrix3d slave_delta = s.linear() * slave_anchor.linear().transpose();
      EXPECT_LT(maxAbs(slave_delta - expected_delta), 1e-10);
      if (params.scale_rotation == 1.0) {
        // Unscaled rotation: the slave's change is the master's, conjugated into the slave base.
        EXPECT_LT(maxAbs(slave_delta - r * master_delta.toRotationMatrix() * r.transpose()), 1e-10);
      }
      EXPECT_LT(maxAbs(s.linear().transpose() * s.linear() - Eigen::Matrix3d::Identity()), 1e-12);
    }
    // Rigid-image invariants between any two samples: distances scale by c_t; with c_r = 1 the
    // relative rotation angles are preserved.
    for (size_t i = 0; i < path.size(); i += 7) {
      for (size_t j = i + 3; j < path.size(); j += 11) {
        const double master_distance = (path[i].pose.translation() - path[j].pose.translation()).norm();
        const double slave_distance = (targets[i].translation() - targets[j].translation()).norm();
        EXPECT_NEAR(slave_distance, params.scale_translation * master_distance, 1e-11);
        if (params.scale_rotation == 1.0) {
          const double master_angle =
              Eigen::AngleAxisd(Eigen::Matrix3d(path[i].pose.linear() * path[j].pose.linear().transpose())).angle();
          const double slave_angle =
              Eigen::AngleAxisd(Eigen::Matrix3d(targets[i].linear() * targets[j].linear().transpose())).angle();
          EXPECT_NEAR(slave_angle, master_angle, 1e-9);
        }
      }
    }
  }
}

TEST(CartesianMapper, TwistAgreesWithConsecutiveTargetsAndEq43) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 40; ++trial) {
    MappingParams params = randomParams(rng);
    if (trial % 2 == 0) params.scale_rotation = 1.0;
    const std::vector<Sample> path = randomPath(rng, 100);
    CartesianMapper mapper(params);
    MappingOutput out;
    mapper.engage(path[0].pose, randomPose(rng), path[0].time, out);
    EXPECT_EQ(out.twist_slave_base, Twist::Zero());
    Transform prev_target = out.slave_base_T_target;
    for (size_t k = 1; k < path.size(); ++k) {
      ASSERT_EQ(mapper.update(path[k].pose, path[k].time, out), MappingStatus::kEngaged);
      const double dt = path[k].time - path[k - 1].time;
      EXPECT_NEAR(out.dt, dt, 1e-15);
      // Integrating the twist over dt from the previous target lands on the new target.
      const Transform integrated = kin::applyDisplacement(prev_target, out.twist_slave_base * dt);
      EXPECT_LT(maxAbs(integrated.matrix() - out.slave_base_T_target.matrix()), 1e-10);
      // And it is the scaled, indexed master twist (eq 4.2, 4.3): always for the translation,
      // for the rotation when c_r = 1.
      const Twist expected = scaledTwist(path[k - 1].pose, path[k].pose, dt, params);
      EXPECT_LT((out.twist_slave_base.head<3>() - expected.head<3>()).norm(), 1e-9);
      if (params.scale_rotation == 1.0) {
        EXPECT_LT((out.twist_slave_base.tail<3>() - expected.tail<3>()).norm(), 1e-8);
      }
      prev_target = out.slave_base_T_target;
    }
  }
}

TEST(CartesianMapper, ClutchReanchorsWithoutJump) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const MappingParams params = randomParams(rng);
    const Eigen::Matrix3d& r = params.slave_base_R_master_base;
    const std::vector<Sample> path = randomPath(rng, 300);
    const size_t release = 100, reengage = 200;
    CartesianMapper mapper(params);
    MappingOutput out;
    const Transform slave_anchor = randomPose(rng);
    mapper.engage(path[0].pose, slave_anchor, path[0].time, out);

    Transform prev = out.slave_base_T_target;
    double largest_step = 0.0;
    for (size_t k = 1; k < path.size(); ++k) {
      if (k == release) mapper.disengage();
      MappingStatus status;
      if (k == reengage) {
        status = mapper.engage(path[k].pose, mapper.lastTarget(), path[k].time, out);
      } else {
        status = mapper.update(path[k].pose, path[k].time, out);
      }
      const bool clutch_open = k >= release && k < reengage;
      EXPECT_EQ(status, clutch_open ? MappingStatus::kDisengaged : MappingStatus::kEngaged);
      EXPECT_EQ(out.movesSlave(), !clutch_open);
      if (clutch_open || k == reengage) {
        EXPECT_EQ(out.twist_slave_base, Twist::Zero());
      }
      largest_step = std::max(largest_step, (out.slave_base_T_target.translation() - prev.translation()).norm());
      if (k == reengage) {
        EXPECT_LT(maxAbs(out.slave_base_T_target.matrix() - prev.matrix()), 1e-15);
      }
      prev = out.slave_base_T_target;
    }
    // The slave moved by the master's engaged motion only (segments [0, release) and
    // [reengage, end)), never by what the master did with the clutch open.
    const auto p = [&](size_t k) { return path[k].pose.translation(); };
    const Eigen::Vector3d engaged_motion = (p(release - 1) - p(0)) + (p(path.size() - 1) - p(reengage));
    const Eigen::Vector3d expected = slave_anchor.translation() + params.scale_translation * r * engaged_motion;
    EXPECT_LT((out.slave_base_T_target.translation() - expected).norm(), 1e-11);
    // No step larger than the scaled largest master step, though the master moved while open.
    double largest_master_step = 0.0;
    for (size_t k = 1; k < path.size(); ++k) largest_master_step = std::max(largest_master_step, (p(k) - p(k - 1)).norm());
    EXPECT_LE(largest_step, params.scale_translation * largest_master_step + 1e-12);
  }
}

TEST(CartesianMapper, DisengagedAtStartMovesNothing) {
  std::mt19937 rng(6);
  const std::vector<Sample> path = randomPath(rng, 50);
  CartesianMapper mapper(MappingParams{});
  MappingOutput out;
  for (const Sample& s : path) {
    EXPECT_EQ(mapper.update(s.pose, s.time, out), MappingStatus::kDisengaged);
    EXPECT_FALSE(out.movesSlave());
    EXPECT_EQ(out.twist_slave_base, Twist::Zero());
    EXPECT_TRUE(out.slave_base_T_target.matrix().isIdentity(0.0));
  }
  EXPECT_FALSE(mapper.engaged());
}

TEST(CartesianMapper, RejectsNonFinitePosesAndKeepsState) {
  std::mt19937 rng(8);
  const std::vector<Sample> path = randomPath(rng, 60);
  const MappingParams params = randomParams(rng);
  const Transform slave_anchor = randomPose(rng);
  CartesianMapper mapper(params), twin(params);  // twin sees the good samples only
  MappingOutput out, twin_out;
  mapper.engage(path[0].pose, slave_anchor, path[0].time, out);
  twin.engage(path[0].pose, slave_anchor, path[0].time, twin_out);
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  for (size_t k = 1; k < path.size(); ++k) {
    if (k % 5 == 0) {
      Transform bad = path[k].pose;
      const int entry = static_cast<int>(k / 5) % 12;  // every rotation and translation entry
      bad.matrix()(entry % 3, entry / 3) = (k % 2 == 0) ? nan : -inf;
      const Transform before = mapper.lastTarget();
      EXPECT_EQ(mapper.update(bad, path[k].time, out), MappingStatus::kRejectedNonFinitePose);
      EXPECT_FALSE(out.movesSlave());
      EXPECT_TRUE(outputFinite(out));
      EXPECT_EQ(out.twist_slave_base, Twist::Zero());
      EXPECT_TRUE(out.slave_base_T_target.isApprox(before, 0.0));
      continue;
    }
    ASSERT_EQ(mapper.update(path[k].pose, path[k].time, out), MappingStatus::kEngaged);
    twin.update(path[k].pose, path[k].time, twin_out);
    EXPECT_TRUE(out.slave_base_T_target.isApprox(twin_out.slave_base_T_target, 0.0));
    EXPECT_EQ(out.twist_slave_base, twin_out.twist_slave_base);
  }
}

TEST(CartesianMapper, RejectsMatricesThatAreNotRotations) {
  std::mt19937 rng(9);
  CartesianMapper mapper(MappingParams{});
  MappingOutput out;
  Transform sheared = randomPose(rng);
  sheared.matrix()(0, 1) += 1e-3;
  Transform reflected = randomPose(rng);
  reflected.matrix().block<3, 1>(0, 2) *= -1.0;
  EXPECT_EQ(mapper.engage(sheared, randomPose(rng), 0.0, out), MappingStatus::kRejectedInvalidRotation);
  EXPECT_EQ(mapper.engage(randomPose(rng), reflected, 0.0, out), MappingStatus::kRejectedInvalidRotation);
  EXPECT_FALSE(mapper.engaged());
  ASSERT_EQ(mapper.engage(randomPose(rng), randomPose(rng), 0.0, out), MappingStatus::kEngaged);
  EXPECT_EQ(mapper.update(sheared, 0.01, out), MappingStatus::kRejectedInvalidRotation);
}

TEST(CartesianMapper, RejectsNonPositiveDt) {
  std::mt19937 rng(10);
  const std::vector<Sample> path = randomPath(rng, 10);
  CartesianMapper mapper(randomParams(rng));
  MappingOutput out;
  const double nan = std::nan("");
  EXPECT_EQ(mapper.engage(path[0].pose, randomPose(rng), nan, out), MappingStatus::kRejectedNonPositiveDt);
  EXPECT_FALSE(mapper.engaged());
  mapper.engage(path[0].pose, randomPose(rng), path[0].time, out);
  ASSERT_EQ(mapper.update(path[1].pose, path[1].time, out), MappingStatus::kEngaged);
  const Transform held = out.slave_base_T_target;
  const double inf = std::numeric_limits<double>::infinity();
  // Repeated, older, NaN and infinitely late sample times: dt <= 0 or not finite.
  for (double time : {path[1].time, path[1].time - 1e-3, path[0].time, nan, inf, -inf}) {
    EXPECT_EQ(mapper.update(path[2].pose, time, out), MappingStatus::kRejectedNonPositiveDt) << time;
    EXPECT_EQ(out.twist_slave_base, Twist::Zero());
    EXPECT_TRUE(out.slave_base_T_target.isApprox(held, 0.0));
    EXPECT_TRUE(outputFinite(out));
  }
  // The stream resumes from the last accepted sample: dt measured from path[1].
  ASSERT_EQ(mapper.update(path[2].pose, path[2].time, out), MappingStatus::kEngaged);
  EXPECT_NEAR(out.dt, path[2].time - path[1].time, 1e-15);
}

TEST(CartesianMapper, ChangingParamsWhileEngagedDoesNotJump) {
  std::mt19937 rng(11);
  const std::vector<Sample> path = randomPath(rng, 100);
  MappingParams params = randomParams(rng);
  CartesianMapper mapper(params);
  MappingOutput out;
  mapper.engage(path[0].pose, randomPose(rng), path[0].time, out);
  for (size_t k = 1; k < 50; ++k) mapper.update(path[k].pose, path[k].time, out);
  const Transform before = out.slave_base_T_target;

  MappingParams bad = params;
  bad.scale_translation = -2.0;
  EXPECT_THROW(mapper.setParams(bad), std::invalid_argument);
  EXPECT_EQ(mapper.params().scale_translation, params.scale_translation);

  params = randomParams(rng);
  mapper.setParams(params);
  EXPECT_TRUE(mapper.engaged());
  // Same master pose as the last sample, later time: the target stays where it was.
  mapper.update(path[49].pose, path[49].time + 0.01, out);
  EXPECT_LT(maxAbs(out.slave_base_T_target.matrix() - before.matrix()), 1e-12);
  // Motion from here on uses the new scale and index rotation.
  mapper.update(path[60].pose, path[60].time, out);
  const Eigen::Vector3d expected = before.translation() + params.scale_translation *
                                   params.slave_base_R_master_base *
                                   (path[60].pose.translation() - path[49].pose.translation());
  EXPECT_LT((out.slave_base_T_target.translation() - expected).norm(), 1e-12);
}

TEST(CartesianMapper, PerCycleCallsDoNotAllocate) {
  std::mt19937 rng(12);
  const std::vector<Sample> path = randomPath(rng, 400);
  const Transform slave_anchor = randomPose(rng);
  const Transform bad = Transform(Eigen::Matrix4d::Constant(std::nan("")));
  CartesianMapper mapper(randomParams(rng));
  MappingOutput out;
  int engaged_cycles = 0;
  test::AllocationScope scope;
  mapper.engage(path[0].pose, slave_anchor, path[0].time, out);
  for (size_t k = 1; k < path.size(); ++k) {
    if (k % 100 == 50) mapper.disengage();
    if (k % 100 == 70) mapper.engage(path[k].pose, mapper.lastTarget(), path[k].time, out);
    mapper.update(bad, path[k].time, out);
    if (mapper.update(path[k].pose, path[k].time, out) == MappingStatus::kEngaged) ++engaged_cycles;
    (void)slaveTarget(slave_anchor, path[0].pose, path[k].pose, mapper.params());
    (void)scaledTwist(path[k - 1].pose, path[k].pose, 0.01, mapper.params());
  }
  EXPECT_EQ(scope.allocations(), 0);
  EXPECT_GT(engaged_cycles, 200);
}

TEST(MappingStatus, EveryStatusHasItsOwnMessage) {
  std::set<std::string> messages;
  for (MappingStatus s : {MappingStatus::kDisengaged, MappingStatus::kEngaged, MappingStatus::kRejectedNonFinitePose,
                          MappingStatus::kRejectedInvalidRotation, MappingStatus::kRejectedNonPositiveDt}) {
    messages.insert(toString(s));
  }
  EXPECT_EQ(messages.size(), 5u);
}

}  // namespace
}  // namespace teleop::mapping
