// Properties of the slave (Titan II) IK solvers: round trips through FK, tracking of the seed's
// chapter 6.2 lines, behaviour at singular configurations, input rejection, allocation-free solve.
#include "teleop/ik/slave_ik.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/jacobian.hpp"
#include "teleop/kinematics/pose_error.hpp"
#include "test_robots.hpp"

namespace teleop::ik {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

const std::vector<SlaveIkMethod> kAllMethods = {SlaveIkMethod::kPseudoInverse,
                                                SlaveIkMethod::kDampedLeastSquares,
                                                SlaveIkMethod::kJacobianTranspose,
                                                SlaveIkMethod::kAdaptiveDamping};

const kin::ChainModel& titanModel() { return test::titan().model; }

kin::Transform eePose(const kin::JointVector& q) {
  kin::ChainData data(titanModel());
  kin::forwardKinematics(titanModel(), q, data);
  return data.base_T_ee();
}

Vector6d taskWeight(const SlaveIkParams& p) {
  Vector6d w;
  w << 1, 1, 1, p.orientation_weight, p.orientation_weight, p.orientation_weight;
  return w;
}

/// Weighted task Jacobian and error computed here, independently of the solver's workspace.
Matrix6d weightedJacobian(const kin::JointVector& q, const SlaveIkParams& p) {
  kin::ChainData data(titanModel());
  kin::forwardKinematics(titanModel(), q, data);
  kin::Jacobian j;
  kin::jacobianBase(titanModel(), data, j);
  return taskWeight(p).asDiagonal() * Matrix6d(j);
}

Vector6d weightedError(const kin::Transform& target, const kin::JointVector& q, const SlaveIkParams& p) {
  return kin::poseError(target, eePose(q)).cwiseProduct(taskWeight(p));
}

Vector6d singularValues(const kin::JointVector& q, const SlaveIkParams& p) {
  return Eigen::JacobiSVD<Matrix6d>(weightedJacobian(q, p)).singularValues();
}

double conditionNumber(const kin::JointVector& q, const SlaveIkParams& p) {
  const Vector6d s = singularValues(q, p);
  return s(0) / s(5);
}

SlaveIkParams paramsFor(SlaveIkMethod method) {
  SlaveIkParams p;
  p.method = method;
  // A damping that tracks well; the seed's 3.5 is tested on its own below.
  if (method == SlaveIkMethod::kDampedLeastSquares) p.damping = 0.05;
  // The transpose rule converges linearly at a rate set by the conditioning: give it more steps.
  if (method == SlaveIkMethod::kJacobianTranspose) p.max_iterations = 2000;
  return p;
}

kin::JointVector randomWithinLimits(std::mt19937& rng) {
  kin::JointVector q(6);
  for (int k = 0; k < 6; ++k) {
    const kin::JointLimits& l = titanModel().limits(k);
    q[k] = std::uniform_real_distribution<double>(l.position_min, l.position_max)(rng);
  }
  return q;
}

kin::JointVector perturbed(const kin::JointVector& q, double amplitude, std::mt19937& rng) {
  kin::JointVector seed = q;
  for (int k = 0; k < 6; ++k) {
    const kin::JointLimits& l = titanModel().limits(k);
    seed[k] = std::clamp(q[k] + std::uniform_real_distribution<double>(-amplitude, amplitude)(rng),
                         l.position_min, l.position_max);
  }
  return seed;
}

bool withinLimits(const kin::JointVector& q) {
  for (int k = 0; k < 6; ++k)
    if (!titanModel().limits(k).contains(q[k])) return false;
  return true;
}

bool isValidStatus(SolveStatus s) {
  return s == SolveStatus::kConverged || s == SolveStatus::kDegraded || s == SolveStatus::kNotConverged ||
         s == SolveStatus::kAtJointLimit;
}

/// Position [m] and orientation [rad] distance between two poses.
double positionError(const kin::Transform& a, const kin::Transform& b) {
  return (a.translation() - b.translation()).norm();
}
double orientationError(const kin::Transform& a, const kin::Transform& b) {
  return kin::rotationVector(a.linear() * b.linear().transpose()).norm();
}

/// Elbow singularity near the outstretched pose: q = 0 except q3, located by golden-section
/// search on the smallest singular value (q = 0 itself is close to, not exactly at, it because
/// of the Titan's link offsets).
kin::JointVector exactElbowSingularity() {
  const SlaveIkParams p;
  auto sigma_min = [&](double q3) {
    kin::JointVector q = kin::JointVector::Zero(6);
    q[2] = q3;
    return singularValues(q, p)(5);
  };
  double lo = -0.6, hi = 0.17;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 200; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    (sigma_min(a) < sigma_min(b) ? hi : lo) = (sigma_min(a) < sigma_min(b) ? b : a);
  }
  kin::JointVector q = kin::JointVector::Zero(6);
  q[2] = 0.5 * (lo + hi);
  return q;
}

// ---------------------------------------------------------------- params

TEST(SlaveIkParams, DefaultsAreValidAndFollowTheSeed) {
  const SlaveIkParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.condition_number_cutoff, 25.0);  // 4.2.1
  EXPECT_EQ(p.damping, 3.5);                   // chapter 6.2
  EXPECT_EQ(p.method, SlaveIkMethod::kDampedLeastSquares);
}

TEST(SlaveIkParams, ValidateNamesTheBadField) {
  struct Case {
    const char* field;
    void (*spoil)(SlaveIkParams&);
  };
  const Case cases[] = {
      {"orientation_weight", [](SlaveIkParams& p) { p.orientation_weight = 0.0; }},
      {"tolerance", [](SlaveIkParams& p) { p.tolerance = std::nan(""); }},
      {"max_iterations", [](SlaveIkParams& p) { p.max_iterations = 0; }},
      {"max_step_rad", [](SlaveIkParams& p) { p.max_step_rad = -0.1; }},
      {"condition_number_cutoff", [](SlaveIkParams& p) { p.condition_number_cutoff = 1.0; }},
      {"max_halvings", [](SlaveIkParams& p) { p.max_halvings = -1; }},
      {"damping", [](SlaveIkParams& p) { p.damping = 0.0; }},
      {"transpose_gain", [](SlaveIkParams& p) { p.transpose_gain = 1.5; }},
      {"singular_threshold", [](SlaveIkParams& p) { p.singular_threshold = std::numeric_limits<double>::infinity(); }},
      {"max_damping", [](SlaveIkParams& p) { p.max_damping = 0.0; }},
      {"method", [](SlaveIkParams& p) { p.method = static_cast<SlaveIkMethod>(17); }},
  };
  for (const Case& c : cases) {
    SlaveIkParams p;
    c.spoil(p);
    try {
      p.validate();
      ADD_FAILURE() << c.field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << e.what();
    }
    EXPECT_THROW(SlaveIk(titanModel(), p), std::invalid_argument) << c.field;
  }
}

TEST(SlaveIkParams, MethodNamesRoundTrip) {
  for (SlaveIkMethod m : kAllMethods) EXPECT_EQ(slaveIkMethodFromString(toString(m)), m);
  EXPECT_FALSE(slaveIkMethodFromString("newton").has_value());
}

// ---------------------------------------------------------------- one step against the equations

// With one iteration and no step clamp, each rule's step must equal its equation evaluated here
// by a different route.
TEST(SlaveIk, OneStepMatchesTheSeedEquations) {
  std::mt19937 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const kin::JointVector q_target = randomWithinLimits(rng);
    const kin::JointVector seed = perturbed(q_target, 0.02, rng);
    SlaveIkParams base;
    if (conditionNumber(seed, base) > 15.0) continue;  // full rank, no cut-off, no halving
    // Keep the seed away from limits so the joint clamp cannot alter the step.
    bool near_limit = false;
    for (int k = 0; k < 6; ++k) {
      const kin::JointLimits& l = titanModel().limits(k);
      near_limit = near_limit || seed[k] - l.position_min < 0.1 || l.position_max - seed[k] < 0.1;
    }
    if (near_limit) continue;
    ++checked;
    const kin::Transform target = eePose(q_target);
    for (SlaveIkMethod method : kAllMethods) {
      SlaveIkParams p = base;
      p.method = method;
      p.damping = 0.3;
      p.max_iterations = 1;
      p.max_step_rad = 10.0;
      const Matrix6d j = weightedJacobian(seed, p);
      const Vector6d e = weightedError(target, seed, p);
      Vector6d expected;
      switch (method) {
        case SlaveIkMethod::kPseudoInverse:  // full rank: J^+ = J^-1 (eq 4.6)
        case SlaveIkMethod::kAdaptiveDamping:  // sigma_min >= eps: no damping
          expected = j.fullPivLu().solve(e);
          break;
        case SlaveIkMethod::kDampedLeastSquares:  // eq 4.10, equivalent to eq 4.11
          expected = (j.transpose() * j + p.damping * p.damping * Matrix6d::Identity()).inverse() *
                     j.transpose() * e;
          break;
        case SlaveIkMethod::kJacobianTranspose: {  // eq 4.18 with Buss's alpha
          const Vector6d jjte = j * j.transpose() * e;
          expected = (e.dot(jjte) / jjte.dot(jjte)) * j.transpose() * e;
          break;
        }
      }
      kin::JointVector q = seed;
      SlaveIk solver(titanModel(), p);
      const SolveResult r = solver.solve(target, q);
      EXPECT_EQ(r.iterations, 1);
      const Vector6d step = q - seed;
      EXPECT_LT((step - expected).norm(), 1e-9 * (1.0 + expected.norm())) << toString(method);
    }
  }
  EXPECT_GE(checked, 5);
}

TEST(SlaveIk, AdaptiveDampingAtAnExactSingularityIsDlsWithMaxDamping) {
  kin::JointVector seed = test::titan().initial_q;
  seed[4] = M_PI / 2;  // wrist axes q4 and q6 aligned
  SlaveIkParams p;
  p.method = SlaveIkMethod::kAdaptiveDamping;
  p.max_iterations = 1;
  p.max_step_rad = 10.0;
  ASSERT_LT(singularValues(seed, p)(5), 1e-12);
  kin::JointVector q_target = seed;
  q_target[0] += 0.01;
  q_target[5] += 0.02;
  const kin::Transform target = eePose(q_target);
  const Matrix6d j = weightedJacobian(seed, p);
  const Vector6d e = weightedError(target, seed, p);
  const double lambda2 = p.max_damping * p.max_damping;
  const Vector6d expected = j.transpose() * (j * j.transpose() + lambda2 * Matrix6d::Identity()).inverse() * e;
  kin::JointVector q = seed;
  const SolveResult r = SlaveIk(titanModel(), p).solve(target, q);
  EXPECT_LT((Vector6d(q - seed) - expected).norm(), 1e-9);
  EXPECT_EQ(r.status, SolveStatus::kDegraded);
}

// ---------------------------------------------------------------- round trips

struct RoundTripStats {
  int trials = 0;
  int converged = 0;
  int mismatched = 0;  ///< converged but FK of the result is not the target (must stay 0)
  int outside_limits = 0;
  int unflagged_failures = 0;  ///< not converged and status kNotConverged without an explanation
};

RoundTripStats roundTrips(const SlaveIkParams& params, double perturbation, int trials,
                          double max_condition, unsigned rng_seed) {
  std::mt19937 rng(rng_seed);
  SlaveIk solver(titanModel(), params);
  RoundTripStats stats;
  while (stats.trials < trials) {
    const kin::JointVector q_target = randomWithinLimits(rng);
    if (conditionNumber(q_target, params) > max_condition) continue;
    ++stats.trials;
    const kin::Transform target = eePose(q_target);
    kin::JointVector q = perturbed(q_target, perturbation, rng);
    const SolveResult r = solver.solve(target, q);
    if (!withinLimits(q)) ++stats.outside_limits;
    if (r.status != SolveStatus::kConverged) continue;
    ++stats.converged;
    const kin::Transform reached = eePose(q);
    // |e_w| <= tol bounds the position error by tol and the orientation error by tol / w.
    if (positionError(reached, target) > params.tolerance + 1e-12 ||
        orientationError(reached, target) > params.tolerance / params.orientation_weight + 1e-12)
      ++stats.mismatched;
  }
  return stats;
}

/// For each method, small (0.05 rad) and moderate (0.3 rad) seeds: 95 % of the round trips
/// converge, every converged one within tolerance, none outside the joint limits.
void expectRoundTrips(const std::vector<SlaveIkMethod>& methods, int trials, double max_condition, unsigned seed) {
  for (SlaveIkMethod method : methods) {
    for (double perturbation : {0.05, 0.3}) {
      const RoundTripStats s = roundTrips(paramsFor(method), perturbation, trials, max_condition, seed);
      SCOPED_TRACE(std::string(toString(method)) + " perturbation " + std::to_string(perturbation));
      EXPECT_GE(s.converged, 0.95 * s.trials);
      EXPECT_EQ(s.mismatched, 0);
      EXPECT_EQ(s.outside_limits, 0);
    }
  }
}

TEST(SlaveIk, RoundTripsOverTheWholeJointRange) {
  // Robust rules: any target inside the limits, small (0.05 rad) and moderate (0.3 rad) seeds.
  expectRoundTrips({SlaveIkMethod::kDampedLeastSquares, SlaveIkMethod::kAdaptiveDamping}, 200, 1e300, 3);
}

TEST(SlaveIk, RoundTripsAwayFromSingularities) {
  // Every rule, targets whose weighted Jacobian has condition number <= 15 (below the cut-off 25).
  expectRoundTrips(kAllMethods, 80, 15.0, 5);
}

TEST(SlaveIk, PseudoInverseFailuresAreAlwaysFlagged) {
  // Over the whole range the cut-off makes the seed's pseudo-inverse fail near singularities;
  // when it does, the status must say why (cut-off/halving -> degraded, or a joint limit).
  std::mt19937 rng(9);
  const SlaveIkParams p = paramsFor(SlaveIkMethod::kPseudoInverse);
  SlaveIk solver(titanModel(), p);
  for (int trial = 0; trial < 200; ++trial) {
    const kin::JointVector q_target = randomWithinLimits(rng);
    kin::JointVector q = perturbed(q_target, 0.05, rng);
    const SolveResult r = solver.solve(eePose(q_target), q);
    EXPECT_NE(r.status, SolveStatus::kNotConverged);
    if (r.status == SolveStatus::kDegraded) {
      EXPECT_GT(r.residual, p.tolerance);
    }
  }
}

TEST(SlaveIk, SeedDampingConvergesOnTenMillisecondSteps) {
  // 10 ms of a 4 cm/s line is 0.4 mm. With lambda = 3.5 each iteration removes only
  // sigma^2 / (sigma^2 + lambda^2) (a few percent) of the error along each singular direction.
  std::mt19937 rng(13);
  SlaveIkParams seed_defaults;  // damping 3.5, 100 iterations
  SlaveIkParams long_budget = seed_defaults;
  long_budget.max_iterations = 1000;
  SlaveIk short_solver(titanModel(), seed_defaults);
  SlaveIk long_solver(titanModel(), long_budget);
  int trials = 0, converged_long = 0, converged_short = 0;
  while (trials < 100) {
    const kin::JointVector q0 = randomWithinLimits(rng);
    if (conditionNumber(q0, seed_defaults) > 15.0) continue;
    ++trials;
    kin::Transform target = eePose(q0);
    const double heading = std::uniform_real_distribution<double>(0, 2 * M_PI)(rng);
    target.translation() += 0.0004 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.5).normalized();
    kin::JointVector q_short = q0, q_long = q0;
    const SolveResult r_short = short_solver.solve(target, q_short);
    const SolveResult r_long = long_solver.solve(target, q_long);
    EXPECT_LT(r_short.residual, 0.0004);  // progress even on the short budget
    EXPECT_LE(r_long.residual, r_short.residual + 1e-12);
    if (r_short.status == SolveStatus::kConverged) ++converged_short;
    if (r_long.status == SolveStatus::kConverged) ++converged_long;
    if (r_short.status != SolveStatus::kConverged) {
      EXPECT_EQ(r_short.status, SolveStatus::kDegraded);
    }
  }
  EXPECT_GE(converged_long, 95);
  // With 100 iterations the seed's damping is not enough to reach 0.1 mm from 0.4 mm.
  EXPECT_LT(converged_short, converged_long);
}

// ---------------------------------------------------------------- tracking (chapter 6.2)

struct TrackingResult {
  double max_position_error = 0.0;     ///< [m]
  double max_orientation_error = 0.0;  ///< [rad]
  int converged_cycles = 0;
  double max_joint_step = 0.0;  ///< [rad] per 10 ms cycle
};

/// From titan().initial_q, EE target moves at `velocity` [m/s] for 5 s, 10 ms steps, orientation
/// held; each cycle is solved from the previous cycle's joints.
TrackingResult track(const SlaveIkParams& params, const Eigen::Vector3d& velocity) {
  SlaveIk solver(titanModel(), params);
  kin::JointVector q = test::titan().initial_q;
  const kin::Transform start = eePose(q);
  TrackingResult out;
  const double dt = 0.01;
  for (int k = 1; k <= 500; ++k) {
    kin::Transform target = start;
    target.translation() += velocity * (k * dt);
    const kin::JointVector q_prev = q;
    const SolveResult r = solver.solve(target, q);
    if (r.status == SolveStatus::kConverged) ++out.converged_cycles;
    const kin::Transform reached = eePose(q);
    out.max_position_error = std::max(out.max_position_error, positionError(reached, target));
    out.max_orientation_error = std::max(out.max_orientation_error, orientationError(reached, target));
    out.max_joint_step = std::max(out.max_joint_step, (q - q_prev).cwiseAbs().maxCoeff());
  }
  return out;
}

const Eigen::Vector3d kLineZ(0.0, 0.0, 0.04);       // +Z 4 cm/s
const Eigen::Vector3d kLineXZ(-0.04, 0.0, 0.04);    // +Z 4 cm/s and -X 4 cm/s

TEST(SlaveIkTracking, ConvergingRulesStayWithinTheTolerance) {
  // Every cycle converges, so the error is bounded by the tolerance (0.1 mm), not by the path.
  for (SlaveIkMethod method : kAllMethods) {
    for (const Eigen::Vector3d& v : {kLineZ, kLineXZ}) {
      const SlaveIkParams p = paramsFor(method);
      const TrackingResult t = track(p, v);
      SCOPED_TRACE(toString(method));
      RecordProperty(std::string("max_position_error_mm_") + toString(method) + (v.x() == 0.0 ? "_z" : "_xz"),
                     std::to_string(t.max_position_error * 1e3));
      EXPECT_EQ(t.converged_cycles, 500);
      EXPECT_LE(t.max_position_error, p.tolerance);
      EXPECT_LE(t.max_orientation_error, p.tolerance / p.orientation_weight);
      // Joint speeds of a 4-6 cm/s EE motion: far below the Titan's 40 deg/s (7 mrad per cycle).
      EXPECT_LT(t.max_joint_step, 0.007);
    }
  }
}

TEST(SlaveIkTracking, SeedDampingLagsButStaysBelowOneMillimetre) {
  // lambda = 3.5 (chapter 6.2): the per-cycle budget cannot remove the error, which builds up to a
  // steady lag; the seed reports a smooth error that peaks early. Bound: 1 mm on both lines.
  const SlaveIkParams p;  // seed defaults
  for (const Eigen::Vector3d& v : {kLineZ, kLineXZ}) {
    const TrackingResult t = track(p, v);
    RecordProperty(std::string("max_position_error_mm_dls3.5") + (v.x() == 0.0 ? "_z" : "_xz"),
                   std::to_string(t.max_position_error * 1e3));
    RecordProperty(std::string("max_orientation_error_mrad_dls3.5") + (v.x() == 0.0 ? "_z" : "_xz"),
                   std::to_string(t.max_orientation_error * 1e3));
    EXPECT_LT(t.max_position_error, 1e-3);
    EXPECT_GT(t.max_position_error, p.tolerance);  // it does lag: the damping is not free
    EXPECT_LT(t.max_orientation_error, 1e-3);
  }
}

// ---------------------------------------------------------------- singular configurations

std::vector<kin::JointVector> singularSeeds() {
  std::vector<kin::JointVector> seeds;
  seeds.push_back(kin::JointVector::Zero(6));  // outstretched (near-singular, sigma_min ~ 0.03 m)
  seeds.push_back(exactElbowSingularity());
  for (double q5 : {M_PI / 2, -M_PI / 2}) {  // wrist axes q4 and q6 aligned
    kin::JointVector q = test::titan().initial_q;
    q[4] = q5;
    seeds.push_back(q);
    kin::JointVector both = exactElbowSingularity();
    both[4] = q5;
    seeds.push_back(both);
  }
  return seeds;
}

std::vector<kin::Transform> targetsAround(const kin::JointVector& q) {
  const kin::Transform here = eePose(q);
  std::vector<kin::Transform> targets;
  kin::Transform outward = here;  // beyond the reach along the arm
  outward.translation() += 0.05 * here.translation().normalized();
  targets.push_back(outward);
  kin::Transform sideways = here;
  sideways.translation() += Eigen::Vector3d(0.01, -0.02, 0.015);
  targets.push_back(sideways);
  kin::Transform turned = here;  // rotation about the aligned wrist's missing axis
  turned.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, 0.8, -0.5).normalized()).toRotationMatrix() *
                    here.linear();
  targets.push_back(turned);
  return targets;
}

TEST(SlaveIkSingular, SeedsAreSingular) {
  const SlaveIkParams p;
  const std::vector<kin::JointVector> seeds = singularSeeds();
  EXPECT_LT(singularValues(seeds[0], p)(5), 0.05);
  for (size_t i = 1; i < seeds.size(); ++i) EXPECT_LT(singularValues(seeds[i], p)(5), 1e-6) << i;
}

TEST(SlaveIkSingular, StepsStayFiniteAndBounded) {
  for (SlaveIkMethod method : kAllMethods) {
    SlaveIkParams p = paramsFor(method);
    p.max_iterations = 1;  // one call = one step, so each step can be checked
    SlaveIk solver(titanModel(), p);
    for (const kin::JointVector& seed : singularSeeds()) {
      for (const kin::Transform& target : targetsAround(seed)) {
        kin::JointVector q = seed;
        for (int step = 0; step < 40; ++step) {
          const kin::JointVector q_prev = q;
          const SolveResult r = solver.solve(target, q);
          SCOPED_TRACE(std::string(toString(method)) + " step " + std::to_string(step));
          ASSERT_TRUE(q.allFinite());
          ASSERT_TRUE(withinLimits(q));
          EXPECT_LE((q - q_prev).cwiseAbs().maxCoeff(), p.max_step_rad + 1e-12);
          EXPECT_TRUE(isValidStatus(r.status));
          EXPECT_TRUE(std::isfinite(r.residual));
          const double sigma = solver.minSingularValue();
          EXPECT_TRUE(std::isfinite(sigma));
          EXPECT_GE(sigma, 0.0);
          // Only the rules that decompose J_w anyway report it in the result.
          const bool decomposes = method == SlaveIkMethod::kPseudoInverse || method == SlaveIkMethod::kAdaptiveDamping;
          if (decomposes) {
            EXPECT_EQ(r.min_singular_value, sigma);
          } else {
            EXPECT_TRUE(std::isnan(r.min_singular_value));
          }
        }
      }
    }
  }
}

TEST(SlaveIkSingular, FullSolvesReportTheSingularity) {
  for (SlaveIkMethod method : kAllMethods) {
    SlaveIk solver(titanModel(), paramsFor(method));
    const std::vector<kin::JointVector> seeds = singularSeeds();
    for (size_t i = 1; i < seeds.size(); ++i) {  // the exact singularities
      kin::JointVector q = seeds[i];
      const SolveResult r = solver.solve(targetsAround(seeds[i])[0], q);
      SCOPED_TRACE(toString(method));
      EXPECT_TRUE(q.allFinite());
      EXPECT_TRUE(std::isfinite(r.residual));
      EXPECT_LT(solver.minSingularValue(), 1e-6);  // the first Jacobian was singular
      EXPECT_GE(r.iterations, 1);
    }
  }
}

// ---------------------------------------------------------------- limits and bad input

TEST(SlaveIk, UnreachableBeyondALimitEndsAtTheLimit) {
  kin::JointVector beyond = test::titan().initial_q;
  beyond[0] = titanModel().limits(0).position_max + 0.3;  // azimuth past +120 deg
  const kin::Transform target = eePose(beyond);
  for (SlaveIkMethod method : {SlaveIkMethod::kDampedLeastSquares, SlaveIkMethod::kAdaptiveDamping,
                               SlaveIkMethod::kPseudoInverse}) {
    kin::JointVector q = test::titan().initial_q;
    q[0] = titanModel().limits(0).position_max - 0.2;
    const SolveResult r = SlaveIk(titanModel(), paramsFor(method)).solve(target, q);
    SCOPED_TRACE(toString(method));
    EXPECT_TRUE(withinLimits(q));
    EXPECT_EQ(q[0], titanModel().limits(0).position_max);
    EXPECT_EQ(r.status, SolveStatus::kAtJointLimit);
  }
}

TEST(SlaveIk, RejectsBadInputWithoutTouchingQ) {
  const kin::Transform good_target = eePose(test::titan().initial_q);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<kin::Transform> bad_targets(4, good_target);
  bad_targets[0].translation().x() = nan;
  bad_targets[1].linear()(1, 2) = inf;
  bad_targets[2].linear() *= 1.1;                                   // not a rotation
  bad_targets[3].linear() = -Eigen::Matrix3d::Identity();           // a reflection
  for (SlaveIkMethod method : kAllMethods) {
    SlaveIk solver(titanModel(), paramsFor(method));
    for (const kin::Transform& target : bad_targets) {
      kin::JointVector q = test::titan().initial_q;
      const SolveResult r = solver.solve(target, q);
      EXPECT_EQ(r.status, SolveStatus::kNotConverged);
      EXPECT_EQ(r.iterations, 0);
      EXPECT_TRUE(q == test::titan().initial_q);
    }
    for (int size : {5, 7}) {
      kin::JointVector q = kin::JointVector::Constant(size, 0.1);
      const kin::JointVector before = q;
      const SolveResult r = solver.solve(good_target, q);
      EXPECT_EQ(r.status, SolveStatus::kNotConverged);
      EXPECT_EQ(q.size(), size);
      EXPECT_TRUE(q == before);
    }
    kin::JointVector q = test::titan().initial_q;
    q[3] = nan;
    const SolveResult r = solver.solve(good_target, q);
    EXPECT_EQ(r.status, SolveStatus::kNotConverged);
    EXPECT_TRUE(std::isnan(q[3]));
    q[3] = test::titan().initial_q[3];
    EXPECT_TRUE(q == test::titan().initial_q);
  }
}

// ---------------------------------------------------------------- real-time safety

TEST(SlaveIk, SolveDoesNotAllocate) {
  const kin::JointVector q0 = test::titan().initial_q;
  kin::Transform target = eePose(q0);
  target.translation() += Eigen::Vector3d(0.02, -0.01, 0.03);
  kin::Transform nan_target = target;
  nan_target.translation().y() = std::numeric_limits<double>::quiet_NaN();
  kin::JointVector singular = q0;
  singular[4] = M_PI / 2;
  const kin::Transform singular_target = targetsAround(singular)[0];
  for (SlaveIkMethod method : kAllMethods) {
    SlaveIk solver(titanModel(), paramsFor(method));
    kin::JointVector q = q0, q_singular = singular, q_bad = q0;
    const test::AllocationScope scope;
    const SolveResult moved = solver.solve(target, q);
    solver.solve(singular_target, q_singular);
    solver.solve(nan_target, q_bad);
    EXPECT_EQ(scope.allocations(), 0) << toString(method);
    EXPECT_GE(moved.iterations, 1);
  }
}

}  // namespace
}  // namespace teleop::ik
