#include "wall_loop.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace teleop::bench {
namespace {

/// What one side sends the other each cycle.
struct MasterToSlave {
  double velocity = 0.0;
  double energy_in = 0.0;
};
struct SlaveToMaster {
  double force = 0.0;
  double energy_in = 0.0;
};

/// A fixed delay of whole cycles: push one sample, get the one from `steps` cycles ago (the
/// first `steps` cycles: a default sample, nothing received yet). 0 steps: passed through.
template <typename T>
class Delay {
 public:
  explicit Delay(int steps) : buffer_(static_cast<std::size_t>(steps)) {}
  T pass(const T& in) {
    if (buffer_.empty()) return in;
    buffer_.push_back(in);
    const T out = buffer_.front();
    buffer_.pop_front();
    return out;
  }

 private:
  std::deque<T> buffer_;
};

double swing(const std::vector<double>& x, std::size_t from, std::size_t to) {
  if (from >= to || to > x.size()) return 0.0;
  const auto [lo, hi] = std::minmax_element(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(to));
  return *hi - *lo;
}

}  // namespace

WallLoopResult runWallLoop(const WallLoopParams& p) {
  if (!(p.dt > 0.0) || p.round_trip_delay_s < 0.0 || !(p.duration_s > 0.0))
    throw std::invalid_argument("wall loop: dt and duration > 0, delay >= 0 expected");
  // Axis x; the wall at x = 0, free space x < 0 (normal -x).
  bilateral::ContactEnvironment wall;
  wall.addPlane({Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX(), p.wall_stiffness, p.wall_damping});
  bilateral::PassivityParams pc = p.passivity_params;
  pc.enabled = p.passivity;
  bilateral::PassivityPort master_port(pc), slave_port(pc);
  bilateral::ForceLimiter limiter(p.limits);
  const int one_way = static_cast<int>(std::lround(0.5 * p.round_trip_delay_s / p.dt));
  Delay<MasterToSlave> to_slave(one_way);
  Delay<SlaveToMaster> to_master(one_way);

  bilateral::MasterDevice device(p.device, Eigen::Vector3d(-p.start_gap, 0.0, 0.0));
  double x_s = -p.start_gap;
  double slave_force = 0.0;          // contact force on the slave, x component
  SlaveToMaster at_master;           // the newest the master has received
  MasterToSlave at_slave;
  WallLoopResult r;
  const int steps = static_cast<int>(std::lround(p.duration_s / p.dt));
  int first_contact = -1;
  for (int k = 0; k < steps; ++k) {
    const double t = k * p.dt;
    // The operator: a spring-damper hand toward a reference moving into the wall, then held.
    const double x_ref = std::min(-p.start_gap + p.approach_speed * t, p.push_depth);
    const double v_ref = x_ref < p.push_depth ? p.approach_speed : 0.0;
    // Master side: the reflected force, bounded, then kept passive against the slave's energy.
    const Eigen::Vector3d reflected(p.force_scale * at_master.force, 0.0, 0.0);
    const Eigen::Vector3d bounded = limiter.limit(reflected, p.dt);
    Eigen::Vector3d applied = master_port.passForce(bounded, device.velocity(), at_master.energy_in, p.dt);
    if (applied.norm() > p.limits.max_force) applied *= p.limits.max_force / applied.norm();
    device.step(Eigen::Vector3d(x_ref, 0.0, 0.0), Eigen::Vector3d(v_ref, 0.0, 0.0), applied, p.dt);
    at_slave = to_slave.pass({device.velocity().x(), master_port.energyIn()});
    // Slave side: the commanded velocity kept passive against the master's energy; the kinematic
    // slave moves as commanded; the wall answers.
    const Eigen::Vector3d contact = wall.forceOnEe(Eigen::Vector3d(x_s, 0.0, 0.0), Eigen::Vector3d::Zero());
    const Eigen::Vector3d v_cmd = slave_port.passVelocity(Eigen::Vector3d(at_slave.velocity, 0.0, 0.0), contact,
                                                          at_slave.energy_in, p.dt);
    const double v_s = v_cmd.x();
    x_s += v_s * p.dt;
    slave_force = wall.forceOnEe(Eigen::Vector3d(x_s, 0.0, 0.0), Eigen::Vector3d(v_s, 0.0, 0.0)).x();
    at_master = to_master.pass({slave_force, slave_port.energyIn()});
    if (first_contact < 0 && x_s > 0.0) first_contact = k;

    const double channel = master_port.energyIn() + slave_port.energyIn() - master_port.energyOut() - slave_port.energyOut();
    r.t.push_back(t);
    r.master_x.push_back(device.position().x());
    r.slave_x.push_back(x_s);
    r.slave_force.push_back(slave_force);
    r.master_force.push_back(applied.x());
    r.channel_energy.push_back(channel);
    r.max_penetration = std::max(r.max_penetration, x_s);
    r.max_master_force = std::max(r.max_master_force, std::abs(applied.x()));
    r.min_channel_energy = std::min(r.min_channel_energy, channel);
  }
  r.contact = first_contact >= 0;
  const std::size_t second = static_cast<std::size_t>(std::lround(1.0 / p.dt));
  if (r.contact) {
    r.first_swing = swing(r.slave_x, static_cast<std::size_t>(first_contact), first_contact + second);
    double sum = 0.0;
    for (std::size_t k = static_cast<std::size_t>(first_contact); k < r.t.size(); ++k) {
      const double e = r.master_force[k] - r.slave_force[k];
      sum += e * e;
    }
    r.force_tracking_rms = std::sqrt(sum / static_cast<double>(r.t.size() - static_cast<std::size_t>(first_contact)));
  }
  r.last_swing = swing(r.slave_x, r.slave_x.size() - second, r.slave_x.size());
  r.dissipated = master_port.dissipated() + slave_port.dissipated();
  r.final_drift = device.position().x() - x_s;
  r.final_operator_force = r.master_force.back();
  return r;
}

}  // namespace teleop::bench
