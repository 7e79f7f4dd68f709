// The bilateral cores (common/bilateral) and the loop model of bench/bilateral: the wall pushes
// and never pulls, the operator's force stays within its bounds and drops to zero at once, the
// passivity controllers keep the channel's output within what entered at the other port over any
// input, and the wall contact that oscillates over a delayed link without them settles with them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "teleop/bilateral/contact_environment.hpp"
#include "teleop/bilateral/force_gate.hpp"
#include "teleop/bilateral/force_limiter.hpp"
#include "teleop/bilateral/master_device.hpp"
#include "teleop/bilateral/passivity_port.hpp"
#include "wall_loop.hpp"

namespace teleop {
namespace {

using bilateral::ContactEnvironment;
using bilateral::ContactPlane;
using bilateral::ForceLimiter;
using bilateral::ForceLimits;
using bilateral::PassivityParams;
using bilateral::PassivityPort;

ContactEnvironment floorAt(double z, double stiffness = 1000.0, double damping = 10.0) {
  ContactEnvironment env;
  env.addPlane({Eigen::Vector3d(0.0, 0.0, z), Eigen::Vector3d::UnitZ(), stiffness, damping});
  return env;
}

TEST(ContactEnvironment, PushesOutOfTheWallAndNeverPulls) {
  const ContactEnvironment env = floorAt(0.1);
  EXPECT_EQ(env.forceOnEe({0.0, 0.0, 0.2}, {0.0, 0.0, -1.0}), Eigen::Vector3d::Zero()) << "free space";
  // 2 mm in, at rest: k delta along the normal.
  EXPECT_TRUE(env.forceOnEe({0.3, -0.2, 0.098}, Eigen::Vector3d::Zero()).isApprox(Eigen::Vector3d(0.0, 0.0, 2.0)));
  EXPECT_NEAR(env.penetration({0.0, 0.0, 0.098}), 0.002, 1e-12);
  // Moving in adds the damper; leaving fast would make the damper pull: cut at zero.
  EXPECT_NEAR(env.forceOnEe({0.0, 0.0, 0.098}, {0.0, 0.0, -0.1}).z(), 3.0, 1e-9);
  EXPECT_EQ(env.forceOnEe({0.0, 0.0, 0.098}, {0.0, 0.0, 1.0}), Eigen::Vector3d::Zero());
  // A corner: both walls push.
  ContactEnvironment corner = floorAt(0.0);
  corner.addPlane({Eigen::Vector3d(0.5, 0.0, 0.0), -Eigen::Vector3d::UnitX(), 2000.0, 0.0});
  EXPECT_TRUE(corner.forceOnEe({0.501, 0.0, -0.001}, Eigen::Vector3d::Zero()).isApprox(Eigen::Vector3d(-2.0, 0.0, 1.0)));
  // Bad input never gives NaN.
  EXPECT_EQ(env.forceOnEe({std::nan(""), 0.0, 0.0}, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
}

TEST(ContactEnvironment, RefusesBadPlanesAtSetUp) {
  ContactEnvironment env;
  EXPECT_THROW(env.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 2.0), 1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(env.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), -1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(env.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, std::nan("")}), std::invalid_argument);
  for (int i = 0; i < ContactEnvironment::kMaxPlanes; ++i) env.addPlane({});
  EXPECT_THROW(env.addPlane({}), std::invalid_argument);
}

TEST(ForceLimiter, BoundsTheForceAndItsRateAndDropsToZeroAtOnce) {
  ForceLimiter limiter({10.0, 1000.0});
  const double dt = 0.001;
  // A 50 N step: the output rises by at most 1 N per cycle and never beyond 10 N.
  double previous = 0.0;
  for (int k = 0; k < 30; ++k) {
    const double now = limiter.limit({0.0, 50.0, 0.0}, dt).norm();
    EXPECT_LE(now - previous, 1000.0 * dt + 1e-12);
    EXPECT_LE(now, 10.0 + 1e-12);
    previous = now;
  }
  EXPECT_NEAR(previous, 10.0, 1e-9);
  // E-stop, disengage, a stale force stream: zero now, not ramped down.
  limiter.zero();
  EXPECT_EQ(limiter.last(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(limiter.limit({0.0, 50.0, 0.0}, dt).norm(), 1.0, 1e-12) << "it rises again from zero";
  // A non-finite force (bad input from the link) is refused: zero, counted.
  EXPECT_EQ(limiter.limit({std::nan(""), 0.0, 0.0}, dt), Eigen::Vector3d::Zero());
  EXPECT_EQ(limiter.refusedCount(), 1);
  EXPECT_THROW(ForceLimiter({0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(ForceLimiter({1.0, std::nan("")}), std::invalid_argument);
}

TEST(ForceGate, OnlyAFreshSampleWhileEngagedReachesTheOperator) {
  using bilateral::ForceGate;
  using bilateral::ForceGateState;
  const ForceGate gate({std::chrono::milliseconds(50), std::chrono::milliseconds(50)});
  const std::int64_t now = 1'000'000'000'000;
  const std::int64_t ms = 1'000'000;
  EXPECT_EQ(gate.check(now, now - 10 * ms, true, false), ForceGateState::kPassing);
  EXPECT_EQ(gate.check(now, now - 10 * ms, true, true), ForceGateState::kEstopped) << "e-stop wins";
  EXPECT_EQ(gate.check(now, now - 10 * ms, false, false), ForceGateState::kDisengaged);
  EXPECT_EQ(gate.check(now, -1, true, false), ForceGateState::kNoSample);
  EXPECT_EQ(gate.check(now, now - 51 * ms, true, false), ForceGateState::kStale) << "a lost or late stream";
  // The clock steps: back by an hour, every held sample is "from the future"; forward, stale.
  EXPECT_EQ(gate.check(now - 3600'000 * ms, now - 10 * ms, true, false), ForceGateState::kFuture);
  EXPECT_EQ(gate.check(now + 3600'000 * ms, now - 10 * ms, true, false), ForceGateState::kStale);
  EXPECT_THROW(ForceGate({std::chrono::nanoseconds(0), std::chrono::milliseconds(1)}), std::invalid_argument);
}

TEST(ForceGate, AClosedGateZeroesTheForceAtOnceAndItRisesAgainAtTheRateBound) {
  using bilateral::ForceGateState;
  ForceLimiter limiter({15.0, 3000.0});
  const Eigen::Vector3d push(0.0, 0.0, -12.0);
  for (int k = 0; k < 20; ++k) (void)bilateral::gatedForce(limiter, ForceGateState::kPassing, push, 0.001);
  EXPECT_NEAR(limiter.last().norm(), 12.0, 1e-9);
  for (ForceGateState closed : {ForceGateState::kEstopped, ForceGateState::kDisengaged, ForceGateState::kStale,
                                ForceGateState::kFuture, ForceGateState::kNoSample}) {
    EXPECT_EQ(bilateral::gatedForce(limiter, closed, push, 0.001), Eigen::Vector3d::Zero()) << toString(closed);
    EXPECT_NEAR(bilateral::gatedForce(limiter, ForceGateState::kPassing, push, 0.001).norm(), 3.0, 1e-9)
        << "after " << toString(closed) << " the force rises from zero, not back to 12 N at once";
  }
}

TEST(MasterDevice, TheHandPullsItAndAReflectedForcePushesItBack) {
  using bilateral::MasterDevice;
  const bilateral::MasterDeviceParams params;  // 0.5 kg, 1 N s/m, hand 400 N/m, 5 N s/m
  const Eigen::Vector3d target(0.1, -0.05, 0.2);
  MasterDevice free_hand(params, Eigen::Vector3d::Zero());
  for (int k = 0; k < 5000; ++k) ASSERT_TRUE(free_hand.step(target, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.001));
  EXPECT_LT((free_hand.position() - target).norm(), 1e-4) << "at rest where the hand means to be";
  // A wall's 4 N pushes back along -z: the hand holds the device where its spring balances it,
  // 4 N / 400 N/m = 10 mm short of its target, as a person's hand would be.
  MasterDevice pushed(params, Eigen::Vector3d::Zero());
  for (int k = 0; k < 5000; ++k) pushed.step(target, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, -4.0), 0.001);
  EXPECT_NEAR(pushed.position().z(), target.z() - 0.01, 1e-4);
  EXPECT_NEAR(pushed.handForce().z(), 4.0, 1e-3);
  // Bad input moves nothing; bad params are refused at set-up.
  const Eigen::Vector3d before = pushed.position();
  EXPECT_FALSE(pushed.step({std::nan(""), 0.0, 0.0}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.001));
  EXPECT_FALSE(pushed.step(target, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0));
  EXPECT_EQ(pushed.position(), before);
  bilateral::MasterDeviceParams massless = params;
  massless.mass = 0.0;
  EXPECT_THROW(MasterDevice(massless, Eigen::Vector3d::Zero()), std::invalid_argument);
}

/// Random power at a port against a remote energy that grows slowly: the channel is asked to put
/// out far more than entered at the other side.
struct Hostile {
  std::mt19937 rng{7};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  Eigen::Vector3d vector(double scale) { return scale * Eigen::Vector3d(u(rng), u(rng), u(rng)); }
};

TEST(PassivityPort, TheForceSideNeverPutsOutMoreThanEnteredAtTheOtherPort) {
  for (bool enabled : {true, false}) {
    PassivityParams params;
    params.enabled = enabled;
    params.max_damping = 1e9;  // the controller unbounded: the property is exact
    PassivityPort port(params);
    Hostile hostile;
    double remote_in = 0.0, worst_excess = 0.0;
    for (int k = 0; k < 20000; ++k) {
      remote_in += 1e-5 * std::abs(hostile.u(hostile.rng));  // nondecreasing, as sent
      const Eigen::Vector3d v = hostile.vector(0.2);
      const Eigen::Vector3d f = port.passForce(hostile.vector(20.0), v, remote_in, 0.001);
      ASSERT_TRUE(f.allFinite());
      worst_excess = std::max(worst_excess, port.energyOut() - remote_in);
    }
    if (enabled) {
      EXPECT_LE(worst_excess, 1e-9) << "the channel put out energy that never entered";
      EXPECT_GT(port.dissipated(), 0.0);
    } else {
      EXPECT_GT(worst_excess, 1.0) << "without the controller the same input is active (the test can fail)";
    }
  }
}

TEST(PassivityPort, TheVelocitySideNeverPutsOutMoreThanEnteredAtTheOtherPort) {
  PassivityParams params;
  params.max_admittance = 1e9;
  PassivityPort port(params);
  Hostile hostile;
  double remote_in = 0.0;
  for (int k = 0; k < 20000; ++k) {
    if (k % 7 == 0) remote_in += 1e-4;  // arrives in bursts; between them it stays (a lost message)
    const Eigen::Vector3d contact = hostile.vector(30.0);
    const Eigen::Vector3d v = port.passVelocity(hostile.vector(0.1), contact, remote_in, 0.001);
    ASSERT_TRUE(v.allFinite());
    ASSERT_LE(port.energyOut(), remote_in + 1e-9) << "cycle " << k;
  }
  EXPECT_LE(port.unremoved(), 1e-12);
}

TEST(PassivityPort, TheForceSideDampsAlongTheForceOnly) {
  PassivityParams params;
  params.max_damping = 1e9;
  PassivityPort port(params);
  // An excess to remove: the channel pushes the device along +x, it moves along +x and +y, and
  // nothing entered at the other port.
  const Eigen::Vector3d force(5.0, 0.0, 0.0);
  const Eigen::Vector3d damped = port.passForce(force, {0.1, 0.3, 0.0}, 0.0, 0.001);
  EXPECT_LT(damped.x(), force.x()) << "the excess along the force is removed";
  EXPECT_EQ(damped.y(), 0.0) << "the motion along the wall (y) is not damped";
  EXPECT_EQ(damped.z(), 0.0);
  EXPECT_LE(port.energyOut(), 1e-12);
  // Moving only across the force puts out no power: the force passes as it is.
  EXPECT_TRUE(port.passForce(force, {0.0, 0.3, -0.2}, 0.0, 0.001).isApprox(force));
}

TEST(PassivityPort, PassesNothingForNonFiniteInputAndActsNotWhilePassive) {
  PassivityPort port(PassivityParams{});
  EXPECT_EQ(port.passForce({1.0, 0.0, 0.0}, {std::nan(""), 0.0, 0.0}, 1.0, 0.001), Eigen::Vector3d::Zero());
  EXPECT_EQ(port.passVelocity({0.1, 0.0, 0.0}, {1.0, 0.0, 0.0}, std::nan(""), 0.001), Eigen::Vector3d::Zero());
  // Plenty of energy from the other side: the force passes unchanged (transparency).
  const Eigen::Vector3d f(3.0, -1.0, 0.5);
  EXPECT_TRUE(port.passForce(f, {0.1, 0.1, 0.0}, 100.0, 0.001).isApprox(f));
  EXPECT_EQ(port.lastGain(), 0.0);
  EXPECT_THROW(PassivityPort({true, -1.0, 0.0}), std::invalid_argument);
}

TEST(WallLoop, ContactOverADelayedLinkOscillatesWithoutPassivityAndSettlesWithIt) {
  // The wall-contact benchmark's runs (docs/bilateral.md): 200 ms round trip, the force bounds on.
  bench::WallLoopParams p;
  p.round_trip_delay_s = 0.2;
  p.passivity = false;
  const bench::WallLoopResult off = bench::runWallLoop(p);
  ASSERT_TRUE(off.contact);
  EXPECT_GT(off.last_swing, 0.01) << "without the controllers the contact keeps bouncing";
  EXPECT_LT(off.min_channel_energy, -0.1) << "the delayed channel made energy";
  EXPECT_LE(off.max_master_force, p.limits.max_force + 1e-9) << "the bound holds even then";
  p.passivity = true;
  const bench::WallLoopResult on = bench::runWallLoop(p);
  ASSERT_TRUE(on.contact);
  EXPECT_LT(on.last_swing, 0.5e-3) << "with them the contact settles";
  EXPECT_GT(on.min_channel_energy, -1e-3) << "and the channel stays (nearly) passive";
  EXPECT_LE(on.max_master_force, p.limits.max_force + 1e-9);
}

TEST(WallLoop, WithoutDelayTheOperatorFeelsTheWall) {
  // Transparency at no delay: at rest against the wall the operator's force equals the slave's
  // contact force, with or without the controllers (they act only on an energy excess).
  for (bool passivity : {false, true}) {
    bench::WallLoopParams p;
    p.passivity = passivity;
    const bench::WallLoopResult r = bench::runWallLoop(p);
    ASSERT_TRUE(r.contact);
    EXPECT_LT(r.last_swing, 0.2e-3) << passivity;
    EXPECT_NEAR(r.master_force.back(), r.slave_force.back(), 0.05) << passivity;
    EXPECT_LT(r.force_tracking_rms, 0.2) << "from the first contact on, what the hand feels is what the slave touches";
    EXPECT_LT(r.slave_force.back(), -1.0) << "the wall pushes the slave back (-x) while the hand pushes in";
  }
}

}  // namespace
}  // namespace teleop
