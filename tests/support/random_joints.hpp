#pragma once
// Random joint configurations for the kinematics tests, and the set-up of their allocation tests:
// both shipped robots, each with its ChainData and one random configuration.
#include <random>

#include "teleop/kinematics/chain_data.hpp"
#include "test_robots.hpp"

namespace teleop::test {

/// n joint angles, each uniform in [-pi, pi).
inline kin::JointVector randomJoints(std::mt19937& rng, int n) {
  constexpr double kPi = 3.14159265358979323846;
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  kin::JointVector q(n);
  for (int j = 0; j < n; ++j) q[j] = angle(rng);
  return q;
}

/// The Titan and the WAM with a ChainData each, at random joints drawn from `seed` (the Titan's
/// first), made before a test counts allocations.
struct BothRobotsAtRandomJoints {
  explicit BothRobotsAtRandomJoints(std::mt19937::result_type seed)
      : rng(seed), q_titan(randomJoints(rng, 6)), q_wam(randomJoints(rng, 7)) {}

  const kin::ChainModel& titan = test::titan().model;
  const kin::ChainModel& wam = test::wam().model;
  kin::ChainData titan_data{titan}, wam_data{wam};
  std::mt19937 rng;
  kin::JointVector q_titan, q_wam;
};

}  // namespace teleop::test
