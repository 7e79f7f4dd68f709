// Master (WAM + gimbal) constrained closed-loop IK: chapter 6 trajectories with each constraint,
// tracking without constraints, singular configurations, bad inputs, allocation-free step().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "allocation_counter.hpp"
#include "teleop/ik/master_ik.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "test_robots.hpp"

namespace teleop {
namespace {

constexpr double kDt = 0.01;  // the seed's 10 ms time step (chapter 6)
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

kin::Transform eeAt(const kin::JointVector& q) {
  const auto& model = test::wam().model;
  kin::ChainData data(model);
  kin::forwardKinematics(model, q, data);
  return data.base_T_ee();
}

/// wam().initial_q with the gimbal pitch (q6) moved off its singularity: at q6 = 0 the gimbal's
/// yaw and roll axes coincide and, with the arm in the X-Z plane, no joint can pitch the EE, so
/// X-Z motions with the orientation held are not feasible from wam().initial_q for any IK.
kin::JointVector regularStart() {
  kin::JointVector q = test::wam().initial_q;
  q[5] = 45.0 * kDeg;
  return q;
}

struct Trace {
  double max_position_error = 0.0, rms_position_error = 0.0, max_orientation_error = 0.0;
  double min_q2 = 1e9, max_q2 = -1e9;
  double first_distance = 0.0, min_distance = 1e9, max_distance = 0.0;
  double min_distance_after_reaching = 1e9;  // obstacle: once within reach_tolerance of the radius
  int active_steps = 0, steps = 0;
  bool finite = true;
};

enum class Watch { kNone, kJointLimit, kObstacle, kJointVolume };

/// Scripted straight line at `velocity` [m/s] from the EE pose at q0, orientation held.
Trace run(const ik::MasterIkParams& params, const kin::JointVector& q0, const Eigen::Vector3d& velocity,
          double duration, Watch watch, const char* label, double reach_tolerance = 1e-3) {
  ik::MasterIk solver(test::wam().model, params);
  kin::JointVector q = q0;
  EXPECT_TRUE(solver.reset(q));
  const kin::Transform start = eeAt(q0);
  Trace t;
  double sum_sq = 0.0;
  bool reached = false;
  const int steps = static_cast<int>(std::lround(duration / kDt));
  for (int i = 1; i <= steps; ++i) {
    kin::Transform desired = start;
    desired.translation() += velocity * (kDt * i);
    const ik::MasterIkResult r = solver.step(desired, kDt, q);
    t.finite = t.finite && q.allFinite() && std::isfinite(r.position_error);
    EXPECT_FALSE(r.input_rejected);
    t.max_position_error = std::max(t.max_position_error, r.position_error);
    t.max_orientation_error = std::max(t.max_orientation_error, r.orientation_error);
    sum_sq += r.position_error * r.position_error;
    t.min_q2 = std::min(t.min_q2, q[1]);
    t.max_q2 = std::max(t.max_q2, q[1]);
    if (r.active_constraint != ik::MasterConstraint::kNone) ++t.active_steps;
    double d = 0.0;
    if (watch == Watch::kJointLimit) d = r.joint_limit_margin;
    if (watch == Watch::kObstacle) d = r.obstacle_distance;
    if (watch == Watch::kJointVolume) d = r.joint_volume_distance;
    if (i == 1) t.first_distance = d;
    t.min_distance = std::min(t.min_distance, d);
    t.max_distance = std::max(t.max_distance, d);
    if (watch == Watch::kObstacle) {
      reached = reached || d >= params.obstacle.radius - reach_tolerance;
      if (reached) t.min_distance_after_reaching = std::min(t.min_distance_after_reaching, d);
    }
  }
  t.steps = steps;
  t.rms_position_error = std::sqrt(sum_sq / steps);
  // One line per scenario: the numbers quoted in docs/ik_master.md.
  std::printf("[scenario] %-34s law=%-9s max|e_p|=%.4f m rms|e_p|=%.4f m max|e_r|=%.4f rad "
              "q2=[%.2f, %.2f] deg dist=[%.4f, %.4f] active=%d/%d\n",
              label, ik::toString(params.law), t.max_position_error, t.rms_position_error,
              t.max_orientation_error, t.min_q2 / kDeg, t.max_q2 / kDeg, t.min_distance, t.max_distance,
              t.active_steps, steps);
  return t;
}

ik::MasterIkParams withLaw(ik::MasterIkLaw law) {
  ik::MasterIkParams p;
  p.law = law;
  return p;
}

class MasterIkLawTest : public ::testing::TestWithParam<ik::MasterIkLaw> {};

std::string lawName(const ::testing::TestParamInfo<ik::MasterIkLaw>& law_info) {
  return ik::toString(law_info.param);
}

INSTANTIATE_TEST_SUITE_P(Laws, MasterIkLawTest,
                         ::testing::Values(ik::MasterIkLaw::kJacobianTranspose,
                                           ik::MasterIkLaw::kDampedLeastSquares),
                         lawName);

// ---- Without constraints -------------------------------------------------------------------

TEST_P(MasterIkLawTest, TracksReachableLineWithoutConstraints) {
  const bool dls = GetParam() == ik::MasterIkLaw::kDampedLeastSquares;
  // +Y leaves the X-Z plane, so it is feasible from the seed's own start too.
  const Trace a = run(withLaw(GetParam()), test::wam().initial_q, {0.0, 0.05, 0.0}, 5.0, Watch::kNone,
                      "free +Y 5cm/s (wam start)");
  const Trace b = run(withLaw(GetParam()), regularStart(), {-0.05, 0.0, 0.0}, 5.0, Watch::kNone,
                      "free -X 5cm/s (regular start)");
  const Trace c = run(withLaw(GetParam()), regularStart(), {0.0, 0.0, 0.04}, 5.0, Watch::kNone,
                      "free +Z 4cm/s (regular start)");
  for (const Trace* t : {&a, &b, &c}) {
    EXPECT_TRUE(t->finite);
    EXPECT_EQ(t->active_steps, 0);
    // Bound: the transpose law lags by about v / (k_p sigma^2) (a few mm at 5 cm/s); the DLS law
    // removes most of the error every cycle.
    EXPECT_LT(t->max_position_error, dls ? 2e-3 : 1e-2);
    EXPECT_LT(t->max_orientation_error, dls ? 2e-3 : 2e-2);
  }
}

TEST_P(MasterIkLawTest, ConvergesToAFixedReachablePose) {
  ik::MasterIk solver(test::wam().model, withLaw(GetParam()));
  kin::JointVector q_target = regularStart();
  q_target[0] += 0.2;
  q_target[1] += 0.15;
  q_target[3] -= 0.3;
  const kin::Transform target = eeAt(q_target);
  kin::JointVector q = regularStart();
  solver.reset(q);
  ik::MasterIkResult r;
  for (int i = 0; i < 500; ++i) r = solver.step(target, kDt, q);
  EXPECT_LT(r.position_error, 1e-4);
  EXPECT_LT(r.orientation_error, 1e-3);
  EXPECT_EQ(r.solve.status, ik::SolveStatus::kConverged);
  // Independent check of the reported error: FK of the returned q.
  EXPECT_LT((eeAt(q).translation() - target.translation()).norm(), 1e-4);
}

// ---- Joint-limit avoidance (4.3.2, chapter 6.1.1) --------------------------------------------

TEST_P(MasterIkLawTest, JointLimitAvoidanceHoldsShoulderPitch) {
  ik::MasterIkParams p = withLaw(GetParam());
  p.joint_limit.enabled = true;
  const double limit = p.joint_limit.limit;  // -30 deg
  const double overshoot = 1.0 * kDeg;
  // -X pulls the shoulder pitch negative past -30 deg without the constraint.
  const Trace free = run(withLaw(GetParam()), test::wam().initial_q, {-0.05, 0.0, 0.0}, 8.0, Watch::kNone,
                         "free -X 5cm/s (wam start)");
  ASSERT_LT(free.min_q2, limit - 5.0 * kDeg) << "trajectory does not test the constraint";
  const Trace mx = run(p, test::wam().initial_q, {-0.05, 0.0, 0.0}, 8.0, Watch::kJointLimit,
                       "JLA -X 5cm/s (wam start)");
  // With this table's sign convention +Y drives the shoulder pitch positive, away from -30 deg.
  const Trace py = run(p, test::wam().initial_q, {0.0, 0.05, 0.0}, 8.0, Watch::kJointLimit,
                       "JLA +Y 5cm/s (wam start)");
  for (const Trace* t : {&mx, &py}) {
    EXPECT_TRUE(t->finite);
    EXPECT_GE(t->min_q2, limit - overshoot);
    EXPECT_GE(t->min_distance, -overshoot);
  }
  EXPECT_GT(mx.active_steps, 0);
  // Bounds: once q2 is held, the X-Z motion with the orientation held needs a joint the planar
  // arm lacks, so the error grows after the lock (the seed's Fig 6.2-6.3 show the same
  // behaviour): 8 s at 5 cm/s from the lock stays below 0.15 m.
  EXPECT_LT(mx.max_position_error, 0.15);
  EXPECT_LT(py.max_position_error, 1e-2);
}

// ---- Obstacle avoidance (4.3.3, chapter 6.1.2) -----------------------------------------------

TEST_P(MasterIkLawTest, ObstacleAvoidingPointLeavesAndStaysOutOfSphere) {
  ik::MasterIkParams p = withLaw(GetParam());
  p.obstacle.enabled = true;
  const double radius = p.obstacle.radius;
  // [m]. The transpose law only weighs the row against the EE rows (a stiff spring, not a hard
  // constraint), so where the EE task pulls against it the point settles up to ~1 cm inside the radius (measured 1.0 cm from the seed's start on +Z).
  const bool dls = GetParam() == ik::MasterIkLaw::kDampedLeastSquares;
  const double tolerance = dls ? 2e-3 : 0.012;
  struct Case {
    kin::JointVector q0;
    Eigen::Vector3d v;
    const char* label;
    double bound;
  };
  // Start: config/scenarios/obstacle_plus_*.yaml (the avoiding point 14 mm inside the sphere,
  // q2 = 20 deg so q1 and q3 are apart). Bounds [m]: the EE leaves the line while the row pushes
  // the point out (at most max_ee_speed dt = 1.5 mm per cycle), then returns to it.
  kin::JointVector obstacle_start(7);
  obstacle_start << -20, 20, 0, 60, 0, 45, 0;
  obstacle_start *= kDeg;
  const Case cases[] = {
      {obstacle_start, {0.0, 0.0, 0.04}, "obstacle +Z 4cm/s (scenario start)", 0.03},
      {obstacle_start, {0.0, 0.05, 0.0}, "obstacle +Y 5cm/s (scenario start)", 0.03},
  };
  for (const Case& c : cases) {
    const Trace t = run(p, c.q0, c.v, 8.0, Watch::kObstacle, c.label, tolerance);
    EXPECT_TRUE(t.finite) << c.label;
    // Fig 6.10: the avoiding point starts inside the sphere and is pushed out to the radius.
    EXPECT_LT(t.first_distance, radius) << c.label;
    EXPECT_GE(t.max_distance, radius - tolerance) << c.label;
    EXPECT_GE(t.min_distance_after_reaching, radius - tolerance) << c.label;
    EXPECT_LT(t.max_position_error, c.bound) << c.label;
  }
}

// ---- JVLC (4.3.4, chapter 6.1.3) ------------------------------------------------------------

TEST_P(MasterIkLawTest, JointVolumeKeepsJointFourInsideSphere) {
  ik::MasterIkParams p = withLaw(GetParam());
  p.joint_volume.enabled = true;
  const double radius = p.joint_volume.radius;
  // [m]. DLS holds the sphere; the transpose law's spring gives way by up to ~2 cm while the EE
  // is pulled 0.2 m beyond what the sphere allows (the stiffness is capped by the stability of the
  // explicit sub-steps, alpha k |row|^2 h < 2).
  const double tolerance = GetParam() == ik::MasterIkLaw::kDampedLeastSquares ? 2e-3 : 0.025;
  // +X moves joint four forward out of the sphere without the constraint.
  const Trace free = run(withLaw(GetParam()), test::wam().initial_q, {0.05, 0.0, 0.0}, 8.0, Watch::kNone,
                         "free +X 5cm/s (wam start)");
  ASSERT_TRUE(free.finite);
  const Trace px = run(p, test::wam().initial_q, {0.05, 0.0, 0.0}, 8.0, Watch::kJointVolume,
                       "JVLC +X 5cm/s (wam start)");
  const Trace pz = run(p, test::wam().initial_q, {0.0, 0.0, 0.05}, 5.0, Watch::kJointVolume,
                       "JVLC +Z 5cm/s (wam start)");
  const Trace px_regular = run(p, regularStart(), {0.05, 0.0, 0.0}, 8.0, Watch::kJointVolume,
                               "JVLC +X 5cm/s (regular start)");
  for (const Trace* t : {&px, &pz, &px_regular}) {
    EXPECT_TRUE(t->finite);
    EXPECT_LE(t->max_distance, radius + tolerance);
  }
  EXPECT_GT(px.active_steps, 0);
  // Bounds: joint four inside 6 in limits the EE to about 0.18 m of forward travel, so a 0.4 m
  // line cannot be followed to its end (that is the constraint's purpose); 0.25 m bounds the rest.
  EXPECT_LT(px.max_position_error, 0.25);
  EXPECT_LT(px_regular.max_position_error, 0.25);
  EXPECT_LT(pz.max_position_error, 0.2);
}

// ---- Several constraints, singularities, bad inputs, allocation ------------------------------

TEST_P(MasterIkLawTest, AtMostOneConstraintActive) {
  ik::MasterIkParams p = withLaw(GetParam());
  p.joint_limit.enabled = p.obstacle.enabled = p.joint_volume.enabled = true;
  // An obstacle behind the upper arm, with the avoiding point inside it from wam().initial_q, so
  // its row is active from the start and the others must wait.
  p.obstacle.centre_base = {-0.12, 0.0, 0.42};
  ik::MasterIk solver(test::wam().model, p);
  kin::JointVector q = test::wam().initial_q;
  solver.reset(q);
  const kin::Transform start = eeAt(q);
  int blocked = 0;
  for (int i = 1; i <= 600; ++i) {
    kin::Transform desired = start;
    desired.translation() += Eigen::Vector3d(-0.05, 0.0, 0.0) * (kDt * i);
    const ik::MasterIkResult r = solver.step(desired, kDt, q);
    ASSERT_TRUE(q.allFinite());
    blocked += r.blocked_constraints;
    // Reported distance matches the active constraint's own field.
    if (r.active_constraint == ik::MasterConstraint::kJointLimit) {
      EXPECT_EQ(r.constraint_distance, r.joint_limit_margin);
    }
    if (r.active_constraint == ik::MasterConstraint::kObstacle) {
      EXPECT_EQ(r.constraint_distance, r.obstacle_distance);
    }
    if (r.active_constraint == ik::MasterConstraint::kJointVolume) {
      EXPECT_EQ(r.constraint_distance, r.joint_volume_distance);
    }
  }
  // DLS: the JVLC's sphere is reached on -X while another row is active, so one of them waits.
  if (GetParam() == ik::MasterIkLaw::kDampedLeastSquares) {
    EXPECT_GT(blocked, 0);
  }
}

TEST_P(MasterIkLawTest, FiniteBoundedStepsAtSingularConfigurations) {
  const auto& model = test::wam().model;
  ik::MasterIkParams p = withLaw(GetParam());
  p.joint_volume.enabled = true;
  ik::MasterIk solver(model, p);
  kin::JointVector stretched = kin::JointVector::Zero(7);
  stretched[3] = 180.0 * kDeg;  // elbow folded back: the forearm along the upper arm
  for (const kin::JointVector& q0 : {test::wam().initial_q, kin::JointVector(kin::JointVector::Zero(7)), stretched}) {
    kin::JointVector q = q0;
    solver.reset(q);
    kin::Transform far = eeAt(q0);
    far.translation() += Eigen::Vector3d(2.0, 1.0, 1.0);  // unreachable: pulls along singular directions
    for (int i = 0; i < 50; ++i) {
      const kin::JointVector before = q;
      const ik::MasterIkResult r = solver.step(far, kDt, q);
      ASSERT_TRUE(q.allFinite());
      ASSERT_TRUE(std::isfinite(r.solve.residual));
      ASSERT_TRUE(std::isfinite(r.solve.min_singular_value));
      // No joint moves faster than its velocity limit.
      for (int j = 0; j < 7; ++j)
        ASSERT_LE(std::abs(q[j] - before[j]), model.limits(j).velocity_max * kDt * (1 + 1e-9));
    }
  }
  // Upper arm vertical, elbow at 90 deg, gimbal at zero: q1 || q3 and q5 || q7, so the solver
  // reports sigma_min ~ 0 (wam.yaml's start tilts the gimbal pitch to avoid exactly this).
  kin::JointVector q = kin::JointVector::Zero(7);
  q[3] = 90.0 * kDeg;
  solver.reset(q);
  const ik::MasterIkResult r = solver.step(eeAt(q), kDt, q);
  EXPECT_LT(r.solve.min_singular_value, 1e-6);
}

TEST(MasterIk, RejectsBadInputsWithoutTouchingQ) {
  ik::MasterIk solver(test::wam().model, ik::MasterIkParams{});
  const kin::JointVector q0 = test::wam().initial_q;
  kin::JointVector q = q0;
  solver.reset(q);
  kin::Transform nan_pose = eeAt(q0);
  nan_pose.translation().x() = std::nan("");
  kin::Transform not_rotation = eeAt(q0);
  not_rotation.linear() *= 2.0;
  for (const kin::Transform& bad : {nan_pose, not_rotation}) {
    const ik::MasterIkResult r = solver.step(bad, kDt, q);
    EXPECT_TRUE(r.input_rejected);
    EXPECT_EQ(r.solve.iterations, 0);
    EXPECT_EQ(q, q0);
  }
  for (double dt : {0.0, -0.01, std::nan("")}) {
    EXPECT_TRUE(solver.step(eeAt(q0), dt, q).input_rejected);
    EXPECT_EQ(q, q0);
  }
  kin::JointVector q_nan = q0;
  q_nan[2] = std::nan("");
  EXPECT_TRUE(solver.step(eeAt(q0), kDt, q_nan).input_rejected);
  kin::JointVector q_short = kin::JointVector::Zero(6);
  EXPECT_TRUE(solver.step(eeAt(q0), kDt, q_short).input_rejected);
  EXPECT_FALSE(solver.reset(q_short));
}

TEST_P(MasterIkLawTest, StepDoesNotAllocate) {
 for (ik::ConstraintActivation activation : {ik::ConstraintActivation::kSwitch, ik::ConstraintActivation::kBlend}) {
  ik::MasterIkParams p = withLaw(GetParam());
  p.joint_limit.enabled = p.obstacle.enabled = p.joint_volume.enabled = true;
  p.activation = activation;
  p.obstacle.correction_limit = 0.005;  // the clamp's path too
  ik::MasterIk solver(test::wam().model, p);
  kin::JointVector q = test::wam().initial_q;
  solver.reset(q);
  kin::Transform desired = eeAt(q);
  long allocations = 0;
  {
    test::AllocationScope scope;
    for (int i = 0; i < 300; ++i) {
      desired.translation() += Eigen::Vector3d(-0.0005, 0.0002, 0.0003);
      const ik::MasterIkResult r = solver.step(desired, kDt, q);
      (void)r;
    }
    solver.reset(q);
    allocations = scope.allocations();
  }
  EXPECT_EQ(allocations, 0) << ik::toString(activation);
 }
}

TEST(MasterIk, JointVolumeCentreIsJointFourAtReset) {
  ik::MasterIk solver(test::wam().model, ik::MasterIkParams{});
  const kin::JointVector q0 = regularStart();
  solver.reset(q0);
  // Origin of frame 3 (Table 3.1) at q1 = q2 = 0: (a3 cos q3, a3 sin q3, d3).
  EXPECT_NEAR((solver.jointVolumeCentre() - Eigen::Vector3d(0.045, 0.0, 0.55)).norm(), 0.0, 1e-12);
  // The avoiding point lies 0.45 m from the base origin on the line to joint four.
  const Eigen::Vector3d p_o = solver.avoidingPoint(q0);
  EXPECT_NEAR(p_o.norm(), 0.45, 1e-12);
  EXPECT_NEAR(p_o.normalized().dot(solver.jointVolumeCentre().normalized()), 1.0, 1e-12);
}

TEST(MasterIkParams, ValidateNamesTheField) {
  const auto expectField = [](const ik::MasterIkParams& p, const std::string& field) {
    try {
      p.validate();
      ADD_FAILURE() << "no throw for " << field;
    } catch (const std::invalid_argument& e) {
      // "key = value: expected ...", the one format of every params validate().
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(field, 0), 0u) << message;
      EXPECT_NE(message.find(": expected "), std::string::npos) << message;
    }
  };
  EXPECT_NO_THROW(ik::MasterIkParams{}.validate());
  ik::MasterIkParams p;
  p.alpha = 0.0;
  expectField(p, "alpha");
  p = {};
  p.substeps = 0;
  expectField(p, "substeps");
  p = {};
  p.damping = std::nan("");
  expectField(p, "damping");
  p = {};
  p.obstacle.radius = -1.0;
  expectField(p, "obstacle.radius");
  p = {};
  p.obstacle.centre_base.x() = std::nan("");
  expectField(p, "obstacle.centre_base");
  p = {};
  p.joint_volume.activation_margin = 0.01;
  expectField(p, "joint_volume.activation_margin");
  p = {};
  p.joint_limit.release_margin = -1.0;
  expectField(p, "joint_limit.release_margin");
  p = {};
  p.velocity_limit_scale = 1.5;
  expectField(p, "velocity_limit_scale");
  // An enum cast from a number none of its values has: named, with the words it may be.
  p = {};
  p.law = static_cast<ik::MasterIkLaw>(9);
  expectField(p, "law");
  p = {};
  p.activation = static_cast<ik::ConstraintActivation>(9);
  expectField(p, "activation");
  p = {};
  p.joint_limit.side = static_cast<ik::JointLimitSide>(9);
  expectField(p, "joint_limit.side");
  // Model-dependent fields are checked by the constructor.
  p = {};
  p.joint_limit.joint_index = 7;
  EXPECT_THROW(ik::MasterIk(test::wam().model, p), std::invalid_argument);
  p = {};
  p.joint_volume.frame = 8;
  EXPECT_THROW(ik::MasterIk(test::wam().model, p), std::invalid_argument);
  EXPECT_EQ(ik::masterIkLawFromString("dls"), ik::MasterIkLaw::kDampedLeastSquares);
  EXPECT_EQ(ik::masterIkLawFromString("transpose"), ik::MasterIkLaw::kJacobianTranspose);
  EXPECT_FALSE(ik::masterIkLawFromString("pinv").has_value());
  p = {};
  p.max_ee_speed = -0.1;
  expectField(p, "max_ee_speed");
  p = {};
  p.obstacle.correction_limit = -1.0;
  expectField(p, "obstacle.correction_limit");
  p = {};
  p.joint_volume.blend_width = 0.0;
  expectField(p, "joint_volume.blend_width");
  EXPECT_EQ(ik::constraintActivationFromString("blend"), ik::ConstraintActivation::kBlend);
  EXPECT_FALSE(ik::constraintActivationFromString("smooth").has_value());
}

// ---- Per-cycle step bound, blended activation, extended-Jacobian conditioning ----------------

kin::JointVector degrees(std::initializer_list<double> values) {
  kin::JointVector q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v * kDeg;
  return q;
}

// Largest EE move of one cycle [m] over `steps` cycles holding the start pose plus `velocity`.
double largestEeStep(const ik::MasterIkParams& p, kin::JointVector q, const Eigen::Vector3d& velocity, int steps) {
  ik::MasterIk solver(test::wam().model, p);
  solver.reset(q);
  const kin::Transform start = eeAt(q);
  double largest = 0.0;
  for (int i = 1; i <= steps; ++i) {
    kin::Transform desired = start;
    desired.translation() += velocity * (kDt * i);
    const Eigen::Vector3d before = eeAt(q).translation();
    solver.step(desired, kDt, q);
    largest = std::max(largest, (eeAt(q).translation() - before).norm());
  }
  return largest;
}

TEST_P(MasterIkLawTest, EeStepPerCycleIsBounded) {
  // The obstacle scenarios' start: the avoiding point 14 mm inside the sphere, so the row pushes
  // hard in the first cycles. With the bound, no cycle moves the EE more than max_ee_speed dt;
  // without it the same start jolts the EE by several times that.
  ik::MasterIkParams p = withLaw(GetParam());
  p.obstacle.enabled = true;
  const kin::JointVector q0 = degrees({-20, 20, 0, 60, 0, 45, 0});
  const double bounded = largestEeStep(p, q0, {0.0, 0.0, 0.04}, 200);
  EXPECT_LE(bounded, p.max_ee_speed * kDt + 1e-9);
  if (GetParam() == ik::MasterIkLaw::kJacobianTranspose) {
    p.max_ee_speed = 0.0;
    EXPECT_GT(largestEeStep(p, q0, {0.0, 0.0, 0.04}, 200), 2.0 * 0.15 * kDt);
  }
}

TEST_P(MasterIkLawTest, BlendedActivationRampsTheWeight) {
  // jla_minus_x: -X drives q2 to the -30 deg lock. Blended, the row's weight rises through
  // (0, 1) over several cycles instead of jumping from 0 to 1, and the lock still holds.
  ik::MasterIkParams p = withLaw(GetParam());
  p.joint_limit.enabled = true;
  p.activation = ik::ConstraintActivation::kBlend;
  ik::MasterIk solver(test::wam().model, p);
  kin::JointVector q = degrees({0, -20, 30, 60, 0, 45, 0});
  solver.reset(q);
  const kin::Transform start = eeAt(q);
  int partial = 0;
  double previous = 0.0, largest_change = 0.0, min_q2 = 0.0;
  for (int i = 1; i <= 500; ++i) {
    kin::Transform desired = start;
    desired.translation() += Eigen::Vector3d(-0.05, 0.0, 0.0) * (kDt * i);
    const ik::MasterIkResult r = solver.step(desired, kDt, q);
    if (r.constraint_weight > 0.0 && r.constraint_weight < 1.0) ++partial;
    largest_change = std::max(largest_change, std::abs(r.constraint_weight - previous));
    previous = r.constraint_weight;
    min_q2 = std::min(min_q2, q[1]);
  }
  EXPECT_GE(partial, 3);
  EXPECT_LT(largest_change, 0.6);
  EXPECT_GE(min_q2, p.joint_limit.limit - 0.5 * kDeg);
}

TEST(MasterIk, ExtendedJacobianConditioningIsReported) {
  // q2 = 0 puts q1 and q3 on one axis: the obstacle row cannot be met without the EE (0); the
  // obstacle scenarios' start is well conditioned.
  ik::MasterIkParams p;
  p.obstacle.enabled = true;
  ik::MasterIk solver(test::wam().model, p);
  kin::JointVector q = test::wam().initial_q;
  solver.reset(q);
  EXPECT_LT(solver.step(eeAt(q), kDt, q).extended_min_singular_value, 1e-6);
  q = degrees({-20, 20, 0, 60, 0, 45, 0});
  solver.reset(q);
  EXPECT_GT(solver.step(eeAt(q), kDt, q).extended_min_singular_value, 0.05);
  ik::MasterIk unconstrained(test::wam().model, ik::MasterIkParams{});
  EXPECT_EQ(unconstrained.step(eeAt(q), kDt, q).extended_min_singular_value, 0.0);
}

}  // namespace
}  // namespace teleop
