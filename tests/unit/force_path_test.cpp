// The force path of bilateral teleoperation (docs/bilateral.md), piece by piece: the EE wrench
// estimated from joint efforts inverts tau = J^T w on the real arms and stays bounded at a
// singularity; the force comes back to the master frame by the transpose of the index rotation
// (so the power the two ports exchange matches); the walls survive the text a driver param
// carries them in; the master lets a force reach the hand only when engaged, clutched in and not
// e-stopped; the simulated master held by a modelled hand gives way to a displayed force by
// f / k_h; and the scenario reader checks and normalises its contact planes.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "master_core.hpp"
#include "sim_contact_text.hpp"
#include "sim_master_driver.hpp"
#include "teleop/bilateral/contact_environment.hpp"
#include "teleop/bilateral/ee_wrench.hpp"
#include "teleop/bilateral/master_device.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/kinematics/types.hpp"
#include "teleop/mapping/force_mapping.hpp"
#include "teleop/mapping/mapping_params.hpp"

namespace teleop {
namespace {

using bilateral::ContactEnvironment;
using bilateral::ContactPlane;
using bilateral::EeWrench;
using Vector6d = Eigen::Matrix<double, 6, 1>;

const std::string kSource = TELEOP_SOURCE_DIR;

config::RobotConfig titan() { return config::loadRobotConfig(kSource + "/config/robots/titan.yaml"); }
config::RobotConfig wam() { return config::loadRobotConfig(kSource + "/config/robots/wam.yaml"); }

kin::JointVector degrees(std::initializer_list<double> values) {
  kin::JointVector q(static_cast<int>(values.size()));
  int i = 0;
  for (double v : values) q[i++] = v * M_PI / 180.0;
  return q;
}

kin::Jacobian jacobianAt(const kin::ChainModel& model, const kin::JointVector& q) {
  kin::ChainData data(model);
  kin::forwardKinematics(model, q, data);
  kin::Jacobian jacobian(6, model.jointCount());
  kin::jacobianBase(model, data, jacobian);
  return jacobian;
}

Eigen::Vector3d eeAt(const kin::ChainModel& model, const kin::JointVector& q) {
  kin::ChainData data(model);
  kin::forwardKinematics(model, q, data);
  return data.base_T_ee().translation();
}

Eigen::JacobiSVD<Eigen::MatrixXd> svdOf(const kin::Jacobian& jacobian) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(jacobian),
                                           Eigen::ComputeFullU | Eigen::ComputeFullV);
}

double smallestSingularValue(const kin::Jacobian& jacobian) {
  const Eigen::VectorXd s = svdOf(jacobian).singularValues();
  return s[s.size() - 1];
}

Vector6d asVector(const EeWrench& w) {
  Vector6d v;
  v << w.force, w.torque;
  return v;
}

// ---- the EE wrench from joint efforts -------------------------------------------------------

// The damped solve w_est = (J J^T + l^2 I)^-1 J J^T w shrinks each singular direction by
// s^2 / (s^2 + l^2): at a pose with smallest singular value s_min the relative error is at most
// l^2 / (s_min^2 + l^2). The expectations below use that bound (plus rounding).
double dampingBound(double s_min, double lambda = 1e-3) {
  return lambda * lambda / (s_min * s_min + lambda * lambda);
}

TEST(EeWrench, RecoversAKnownWrenchOnTheTitanAtWellConditionedPoses) {
  const config::RobotConfig robot = titan();
  ASSERT_EQ(robot.model.jointCount(), 6);
  Vector6d w;
  w << 12.0, -30.0, 45.0, 2.5, -4.0, 1.5;  // N, N m
  for (const kin::JointVector& q :
       {robot.initial_q, degrees({0, 60, -120, 75, 0, 0}), degrees({20, 30, -70, 10, 40, -60})}) {
    const kin::Jacobian jacobian = jacobianAt(robot.model, q);
    const double s_min = smallestSingularValue(jacobian);
    ASSERT_GT(s_min, 0.05) << "the pose must be away from a singularity for this check";
    // The static relation: the wrench w at the EE causes the joint torques tau = J^T w.
    const kin::JointVector tau = jacobian.transpose() * w;
    EeWrench estimate;
    ASSERT_TRUE(bilateral::wrenchFromJointEfforts(jacobian, tau, estimate));
    const double relative = (asVector(estimate) - w).norm() / w.norm();
    EXPECT_LT(relative, 1e-4) << "q " << q.transpose();
    EXPECT_LE(relative, dampingBound(s_min) + 1e-12) << "no worse than the damping's own shrinkage";
  }
}

TEST(EeWrench, TheWamDisplaysAForceItsWrenchEstimateReadsBack) {
  // jointEffortsForForce and wrenchFromJointEfforts are each other's inverse on the redundant
  // 7-DOF master (J is 6x7 of full row rank): the force comes back, with no torque.
  const config::RobotConfig robot = wam();
  ASSERT_EQ(robot.model.jointCount(), 7);
  const Eigen::Vector3d f(-5.0, 3.0, 8.0);
  for (const kin::JointVector& q : {robot.initial_q, degrees({20, -30, 15, 100, 30, 40, -20})}) {
    const kin::Jacobian jacobian = jacobianAt(robot.model, q);
    const double s_min = smallestSingularValue(jacobian);
    ASSERT_GT(s_min, 0.02);
    kin::JointVector tau;
    bilateral::jointEffortsForForce(jacobian, f, tau);
    ASSERT_EQ(tau.size(), 7);
    // It is J^T [f; 0], the virtual work of f along each joint's EE velocity.
    for (int j = 0; j < 7; ++j) EXPECT_NEAR(tau[j], jacobian.col(j).head<3>().dot(f), 1e-12);
    EeWrench estimate;
    ASSERT_TRUE(bilateral::wrenchFromJointEfforts(jacobian, tau, estimate));
    const double tolerance = dampingBound(s_min) * f.norm() + 1e-9;
    EXPECT_LT((estimate.force - f).norm(), tolerance) << estimate.force.transpose();
    EXPECT_LT(estimate.torque.norm(), tolerance) << estimate.torque.transpose();
  }
}

TEST(EeWrench, BadInputGivesFalseAndAZeroWrench) {
  const config::RobotConfig robot = titan();
  const kin::Jacobian jacobian = jacobianAt(robot.model, robot.initial_q);
  const EeWrench stale{Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(4.0, 5.0, 6.0)};
  auto expectRefused = [&](const kin::Jacobian& j, const kin::JointVector& tau, const char* what) {
    EeWrench w = stale;  // whatever it held before must not survive
    EXPECT_FALSE(bilateral::wrenchFromJointEfforts(j, tau, w)) << what;
    EXPECT_EQ(w.force, Eigen::Vector3d::Zero()) << what;
    EXPECT_EQ(w.torque, Eigen::Vector3d::Zero()) << what;
  };
  kin::JointVector tau = kin::JointVector::Constant(6, 1.0);
  tau[2] = std::nan("");
  expectRefused(jacobian, tau, "NaN torque");
  tau[2] = std::numeric_limits<double>::infinity();
  expectRefused(jacobian, tau, "infinite torque");
  expectRefused(jacobian, kin::JointVector::Constant(5, 1.0), "5 torques for 6 joints");
  expectRefused(jacobian, kin::JointVector::Constant(7, 1.0), "7 torques for 6 joints");
  kin::Jacobian broken = jacobian;
  broken(1, 3) = std::nan("");
  expectRefused(broken, kin::JointVector::Constant(6, 1.0), "NaN in the Jacobian");
}

TEST(EeWrench, StaysFiniteAndBoundedAtATitanSingularity) {
  const config::RobotConfig robot = titan();
  // Wrist yaw at 90 deg lines the wrist pitch and roll axes up (the robot file keeps its working
  // pose "far from +-90 deg" for this reason): J loses rank. Checked here, not assumed.
  for (const kin::JointVector& q : {degrees({0, 45, -90, 45, 90, 0}), degrees({0, 0, 0, 0, -90, 0})}) {
    const kin::Jacobian jacobian = jacobianAt(robot.model, q);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd = svdOf(jacobian);
    const double s_min = svd.singularValues()[5];
    ASSERT_LT(s_min, 1e-9) << "singular values " << svd.singularValues().transpose();
    // A wrench the arm can see plus a torque along a joint-space direction J^T cannot produce
    // (the null space of J, orthogonal to J^T's range): no wrench explains that part.
    Vector6d w;
    w << 10.0, 0.0, -20.0, 0.0, 3.0, 0.0;
    const Eigen::VectorXd unseen = svd.matrixV().col(5);
    const double c = 200.0;  // N m along the unseen direction
    const kin::JointVector tau_seen = jacobian.transpose() * w;
    const kin::JointVector tau = tau_seen + c * unseen;
    ASSERT_GT((tau - tau_seen).norm(), 100.0);
    const double lambda = 1e-3;
    EeWrench estimate, seen_only;
    ASSERT_TRUE(bilateral::wrenchFromJointEfforts(jacobian, tau, estimate, lambda));
    ASSERT_TRUE(bilateral::wrenchFromJointEfforts(jacobian, tau_seen, seen_only, lambda));
    const Vector6d e = asVector(estimate);
    ASSERT_TRUE(e.allFinite());
    // Damped least squares: each singular direction gains s / (s^2 + l^2) <= 1 / (2 l).
    EXPECT_LE(e.norm(), tau.norm() / (2.0 * lambda));
    // The unseen part moves the estimate by at most c s_min / (s_min^2 + l^2): next to nothing.
    const double unseen_effect = c * s_min / (s_min * s_min + lambda * lambda);
    EXPECT_LE((e - asVector(seen_only)).norm(), unseen_effect + 1e-6);
    // And each seen direction is only shrunk (s^2 / (s^2 + l^2) <= 1): no larger than the wrench.
    EXPECT_LE(e.norm(), w.norm() + unseen_effect + 1e-6);
  }
}

TEST(EeWrench, StaysBoundedNearATitanSingularity) {
  // Close to (not at) the singularity the undamped inverse would amplify a torque along the
  // weakest direction by 1/s_min; the damped one by at most 1/(2 lambda), whatever the torque.
  const config::RobotConfig robot = titan();
  const double lambda = 1e-3;
  for (double wrist_yaw_deg : {89.999, 89.99, 89.9, 89.0}) {
    const kin::Jacobian jacobian = jacobianAt(robot.model, degrees({0, 45, -90, 45, wrist_yaw_deg, 0}));
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd = svdOf(jacobian);
    ASSERT_LT(svd.singularValues()[5], 0.05) << "near the singularity";
    const kin::JointVector tau = 50.0 * svd.matrixV().col(5) + 5.0 * svd.matrixV().col(0);
    EeWrench estimate;
    ASSERT_TRUE(bilateral::wrenchFromJointEfforts(jacobian, tau, estimate, lambda));
    ASSERT_TRUE(asVector(estimate).allFinite());
    EXPECT_LE(asVector(estimate).norm(), tau.norm() / (2.0 * lambda) * (1.0 + 1e-9))
        << "wrist yaw " << wrist_yaw_deg;
  }
}

// ---- the force in the master frame ------------------------------------------------------------

TEST(ForceMapping, ASlaveForceAlongTheIndexedDirectionIsFeltAlongTheMasterDirection) {
  mapping::MappingParams params;
  params.slave_base_R_master_base = mapping::rotationFromRollPitchYaw(0.4, -0.7, 2.1);
  ASSERT_NO_THROW(mapping::validateMappingParams(params));
  const Eigen::Matrix3d& R = params.slave_base_R_master_base;
  ASSERT_FALSE(R.isIdentity(1e-3));
  const double scale = 0.3;
  for (const Eigen::Vector3d& m :
       {Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, -1.0), Eigen::Vector3d(0.3, -2.0, 1.5)}) {
    // A master motion along m is a slave motion along R m; a wall pushing back along R m is felt along m.
    const Eigen::Vector3d felt = mapping::toMasterFrame(R * m, params, scale);
    EXPECT_LT((felt - scale * m).norm(), 1e-12 * m.norm()) << felt.transpose();
  }
}

TEST(ForceMapping, ThePowerAtTheMasterIsTheScaledPowerAtTheSlave) {
  // With the motion mapped by R (scale_translation 1) and the force back by R^T, the work of the
  // felt force on the master's displacement equals scale times the slave force's work on the
  // slave's displacement: the indexing itself creates or loses no energy.
  mapping::MappingParams params;
  params.scale_translation = 1.0;
  params.slave_base_R_master_base = mapping::rotationFromRollPitchYaw(-1.1, 0.25, 0.8);
  const Eigen::Matrix3d& R = params.slave_base_R_master_base;
  const double scale = 1.7;
  const std::vector<Eigen::Vector3d> forces = {{3.0, -1.0, 2.0}, {0.0, 0.0, -9.0}, {-4.5, 7.0, 0.5}};
  const std::vector<Eigen::Vector3d> moves = {{0.01, 0.0, 0.0}, {-0.003, 0.02, 0.007}, {0.0, -0.05, 0.04}};
  for (const Eigen::Vector3d& f_slave : forces) {
    for (const Eigen::Vector3d& dx : moves) {
      const Eigen::Vector3d dx_slave = params.scale_translation * (R * dx);
      const Eigen::Vector3d f_master = mapping::toMasterFrame(f_slave, params, scale);
      EXPECT_NEAR(f_master.dot(dx), scale * f_slave.dot(dx_slave), 1e-12);
    }
    // The rotation keeps the magnitude: only the scale changes it.
    EXPECT_NEAR(mapping::toMasterFrame(f_slave, params, scale).norm(), scale * f_slave.norm(), 1e-12);
  }
}

// ---- the walls as a driver param's text -------------------------------------------------------

TEST(SimContactText, ARoundTripKeepsEveryPlaneExactly) {
  std::vector<ContactPlane> planes;
  planes.push_back({Eigen::Vector3d(1.4459, 0.0, -0.0), Eigen::Vector3d(-1.0, 0.0, 0.0), 20000.0, 10.0});
  planes.push_back(
      {Eigen::Vector3d(1.0 / 3.0, -2.0e-7, 1.0e3), Eigen::Vector3d(1.0, 2.0, -2.0) / 3.0, 0.0, 0.1});
  planes.push_back({Eigen::Vector3d(-0.25, 0.5, 0.75), Eigen::Vector3d(0.6, 0.0, 0.8), 1234.5678901234, 0.0});
  planes.push_back(
      {Eigen::Vector3d(M_PI, -M_E, 1e-300), Eigen::Vector3d(1.0, 1.0, 1.0).normalized(), 1e7, 1e5});
  const std::string text = slave::contactText(planes);
  const ContactEnvironment environment = slave::contactFromText(text);
  ASSERT_EQ(environment.planeCount(), static_cast<int>(planes.size())) << text;
  for (int i = 0; i < environment.planeCount(); ++i) {
    const ContactPlane& back = environment.plane(i);
    const ContactPlane& sent = planes[static_cast<size_t>(i)];
    // 17 significant digits identify a double: the values come back bit for bit.
    EXPECT_EQ(back.point_base, sent.point_base) << "plane " << i;
    EXPECT_EQ(back.normal_base, sent.normal_base) << "plane " << i;
    EXPECT_EQ(back.stiffness, sent.stiffness) << "plane " << i;
    EXPECT_EQ(back.damping, sent.damping) << "plane " << i;
  }
  // No walls: no text, and no text: free space.
  EXPECT_EQ(slave::contactText({}), "");
  EXPECT_EQ(slave::contactFromText("").planeCount(), 0);
}

TEST(SimContactText, RefusesABadSecondPlaneNamingIt) {
  const std::string first = "1,0,0,-1,0,0,1000,5;";
  auto expectRefused = [&](const std::string& second, const char* what) {
    try {
      slave::contactFromText(first + second);
      ADD_FAILURE() << what << ": accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("contact plane 2"), std::string::npos) << what << ": " << e.what();
    }
  };
  expectRefused("0,0,0,0,0,1,1000", "7 values");
  expectRefused("0,0,0,0,0,1,1000,5,1", "9 values");
  expectRefused("0,0,zero,0,0,1,1000,5", "a word for a number");
  expectRefused("0,0,0,0,0,1,1000,5x", "a number with a tail");
  expectRefused("0,0,0,0,0,2,1000,5", "a normal of length 2");
  expectRefused("0,0,0,0,0,0,1000,5", "a zero normal");
  expectRefused("0,0,0,0,0,1,-1000,5", "a negative stiffness");
  // The first plane is fine on its own.
  EXPECT_EQ(slave::contactFromText("1,0,0,-1,0,0,1000,5").planeCount(), 1);
}

// ---- when a force may reach the operator ------------------------------------------------------

TEST(MasterCoreForce, ForceReachesTheHandOnlyEngagedClutchedInAndNotEstopped) {
  master::MasterCore core;
  EXPECT_FALSE(core.forceMayReach()) << "before the first ENGAGE";
  core.onEngage();
  EXPECT_TRUE(core.forceMayReach()) << "engaged";
  core.onDisengage();
  EXPECT_FALSE(core.forceMayReach()) << "clutched out";
  EXPECT_FALSE(core.forceMayReach()) << "still clutched out: nothing but an ENGAGE brings it back";
  core.onEngage();
  EXPECT_TRUE(core.forceMayReach()) << "clutched in again";
  core.onEstop();
  EXPECT_FALSE(core.forceMayReach()) << "e-stopped while engaged";
  EXPECT_EQ(core.onEngage(), master::MasterCore::EngageOutcome::kRefusedEstopped);
  EXPECT_FALSE(core.forceMayReach()) << "an ENGAGE while e-stopped is refused";
  core.onDisengage();
  core.onReset();
  EXPECT_FALSE(core.forceMayReach()) << "a reset alone does not clutch in";
  core.onEngage();
  EXPECT_TRUE(core.forceMayReach()) << "reset, then engaged";
}

TEST(MasterCoreForce, AnEstopBeforeTheFirstEngageKeepsTheForceOff) {
  master::MasterCore core;
  core.onEstop();
  EXPECT_EQ(core.onEngage(), master::MasterCore::EngageOutcome::kRefusedEstopped);
  EXPECT_FALSE(core.forceMayReach());
  core.onReset();
  EXPECT_FALSE(core.forceMayReach()) << "the refused ENGAGE left nothing behind";
  EXPECT_EQ(core.onEngage(), master::MasterCore::EngageOutcome::kStartDriver);
  EXPECT_TRUE(core.forceMayReach());
}

// ---- the simulated master held by a hand ------------------------------------------------------

struct SimMasterSetUp {
  config::RobotConfig robot = wam();
  config::ScenarioConfig scenario =
      config::loadScenario(kSource + "/config/scenarios/contact_wall_plus_x.yaml");
  ik::MasterIkParams ik_params = config::applyScenario(
      scenario, config::loadMasterIkParams(kSource + "/config/master/wam_constraints.yaml"));
  kin::JointVector start = config::masterStartOf(scenario, robot);

  master::SimMasterDriver make() const {
    return master::SimMasterDriver(robot.model, start, ik_params, scenario);
  }
};

// Runs the scenario to its end; with `force` the station displays J^T force every cycle (J at the
// joints just read). Returns the EE position at the last joints.
Eigen::Vector3d runToEnd(const SimMasterSetUp& set_up, master::SimMasterDriver& driver,
                         const Eigen::Vector3d* force) {
  const double dt = set_up.scenario.time_step_s;
  const int max_cycles = static_cast<int>(std::ceil(set_up.scenario.totalDuration() / dt)) + 10;
  driver.start(0);
  kin::JointVector q, qdot;
  int cycles = 0;
  while (!driver.finished() && cycles < max_cycles) {
    ++cycles;
    const auto now_ns = static_cast<std::int64_t>(cycles) * static_cast<std::int64_t>(dt * 1e9);
    EXPECT_TRUE(driver.read(now_ns, q, qdot));
    if (force != nullptr) {
      kin::JointVector tau;
      bilateral::jointEffortsForForce(jacobianAt(set_up.robot.model, q), *force, tau);
      EXPECT_TRUE(driver.displayEffort(tau, dt));
    }
    driver.prepareNext();
  }
  EXPECT_TRUE(driver.finished()) << "after " << cycles << " cycles";
  // The scenario's duration at its step (3.7 s at 10 ms here).
  EXPECT_NEAR(cycles * dt, set_up.scenario.totalDuration(), dt + 1e-9);
  return eeAt(set_up.robot.model, q);
}

TEST(SimMasterHeldByHand, WithoutAHandNothingIsDisplayed) {
  const SimMasterSetUp set_up;
  master::SimMasterDriver driver = set_up.make();
  EXPECT_FALSE(driver.displaysForce());
  EXPECT_FALSE(driver.displayEffort(kin::JointVector::Zero(7), 0.01));
  driver.holdByHand(bilateral::MasterDeviceParams{});
  EXPECT_TRUE(driver.displaysForce());
  EXPECT_TRUE(driver.displayEffort(kin::JointVector::Zero(7), 0.01));
  EXPECT_FALSE(driver.displayEffort(kin::JointVector::Zero(6), 0.01)) << "a torque of another joint count";
}

TEST(SimMasterHeldByHand, AConstantForceHoldsTheHandBackByForceOverItsStiffness) {
  // At rest at the end of the motion the hand's spring balances the displayed force:
  // k_h (x_path - x) + f = 0, so the device (and the arm that follows it) stops f / k_h short.
  const SimMasterSetUp set_up;
  const bilateral::MasterDeviceParams device{};
  master::SimMasterDriver free_driver = set_up.make();
  const Eigen::Vector3d free_end = runToEnd(set_up, free_driver, nullptr);
  // The motion itself: the scenario's displacement from the start.
  const Eigen::Vector3d travel = free_end - eeAt(set_up.robot.model, set_up.start);
  EXPECT_NEAR(travel.x(), 0.05 * 1.2, 1e-3) << travel.transpose();

  master::SimMasterDriver held_free = set_up.make();
  held_free.holdByHand(device);
  const Eigen::Vector3d zero_force = Eigen::Vector3d::Zero();
  const Eigen::Vector3d zero_end = runToEnd(set_up, held_free, &zero_force);
  EXPECT_LT((zero_end - free_end).norm(), 1e-3)
      << "with no force the hand brings the device to the path's end";

  master::SimMasterDriver pushed = set_up.make();
  pushed.holdByHand(device);
  const Eigen::Vector3d force(-5.0, 0.0, 0.0);
  const Eigen::Vector3d pushed_end = runToEnd(set_up, pushed, &force);
  const Eigen::Vector3d expected_offset = force / device.hand_stiffness;  // -12.5 mm along x
  const Eigen::Vector3d offset = pushed_end - free_end;
  EXPECT_NEAR(offset.x(), expected_offset.x(), 2e-3) << offset.transpose();
  EXPECT_LT(offset.x(), 0.0) << "the force pushes the hand back along -x";
  EXPECT_NEAR(offset.y(), 0.0, 2e-3);
  EXPECT_NEAR(offset.z(), 0.0, 2e-3);
}

// ---- the scenario's contact planes --------------------------------------------------------------

std::string scenarioWithContact(const std::string& contact) {
  return "name: contact_test\n"
         "time_step_s: 0.01\n"
         "start_delay_s: 0.5\n"
         "settle_s: 2.0\n"
         "trajectory:\n"
         "  - {velocity_m_s: [0.05, 0.0, 0.0], duration_s: 1.2}\n"
         "constraint: jvlc\n"
         "slave_driver: kinematic\n" +
         contact;
}

config::ScenarioConfig readText(const std::string& text) {
  return config::readScenario(config::ConfigNode::loadString(text, "contact_test.yaml"));
}

// The ConfigError's message, or "" when the text is accepted.
std::string errorOf(const std::string& text) {
  try {
    readText(text);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioContact, ReadsAPlaneAndMakesItsNormalUnit) {
  const config::ScenarioConfig scenario = readText(scenarioWithContact(
      "contact: [{point_m: [1, 0, 0], normal: [-2, 0, 0], stiffness_n_m: 1000, damping_n_s_m: 5}]\n"));
  ASSERT_EQ(scenario.contact.size(), 1u);
  const ContactPlane& plane = scenario.contact[0];
  EXPECT_EQ(plane.point_base, Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_LT((plane.normal_base - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm(), 1e-15)
      << plane.normal_base.transpose();
  EXPECT_EQ(plane.stiffness, 1000.0);
  EXPECT_EQ(plane.damping, 5.0);
  // An oblique normal keeps its direction.
  const config::ScenarioConfig oblique = readText(scenarioWithContact(
      "contact: [{point_m: [0, 0, 0], normal: [0, 3, 4], stiffness_n_m: 1, damping_n_s_m: 0}]\n"));
  ASSERT_EQ(oblique.contact.size(), 1u);
  EXPECT_LT((oblique.contact[0].normal_base - Eigen::Vector3d(0.0, 0.6, 0.8)).norm(), 1e-15);
  // What the reader gives, the slave's environment takes.
  ContactEnvironment environment;
  EXPECT_NO_THROW(environment.addPlane(plane));
  EXPECT_NO_THROW(environment.addPlane(oblique.contact[0]));
  // Without the key: free space.
  EXPECT_TRUE(readText(scenarioWithContact("")).contact.empty());
}

TEST(ScenarioContact, RefusesAZeroNormalAnUnknownKeyAndTooManyPlanes) {
  const std::string zero = errorOf(scenarioWithContact(
      "contact: [{point_m: [1, 0, 0], normal: [0, 0, 0], stiffness_n_m: 1000, damping_n_s_m: 5}]\n"));
  EXPECT_NE(zero.find("normal"), std::string::npos) << "'" << zero << "'";

  const std::string unknown = errorOf(scenarioWithContact(
      "contact: [{point_m: [1, 0, 0], normal: [-1, 0, 0], stiffnes_n_m: 1000, damping_n_s_m: 5}]\n"));
  EXPECT_NE(unknown.find("stiffnes_n_m"), std::string::npos) << "'" << unknown << "'";

  auto planes = [](int count) {
    std::string text = "contact:\n";
    for (int i = 0; i < count; ++i)
      text += "  - {point_m: [" + std::to_string(0.1 * i) +
              ", 0, 0], normal: [-1, 0, 0], stiffness_n_m: 1000, damping_n_s_m: 5}\n";
    return text;
  };
  // ContactEnvironment::kMaxPlanes walls are the most a slave's world holds: 8 read, 9 refused.
  EXPECT_EQ(readText(scenarioWithContact(planes(ContactEnvironment::kMaxPlanes))).contact.size(),
            static_cast<size_t>(ContactEnvironment::kMaxPlanes));
  const std::string nine = errorOf(scenarioWithContact(planes(ContactEnvironment::kMaxPlanes + 1)));
  EXPECT_NE(nine.find("contact"), std::string::npos) << "'" << nine << "'";
  EXPECT_NE(nine.find("9 elements"), std::string::npos) << "'" << nine << "'";
}

}  // namespace
}  // namespace teleop
