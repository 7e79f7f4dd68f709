// teleop-robot-sim: the robot side of an arm behind a wire (docs/drivers.md "The wire"). It owns
// the simulated hydraulic arm of a robot file (first-order lag, velocity limits: the sim
// driver's model) and serves it over UDP with the wire protocol at its own rate: Commands in,
// States out to whoever sent the last Command or Hello. It holds its set-point when Commands
// stop (its own watchdog, as a real arm controller's), and can impair what it sends (--impair) to
// test the station's driver against a bad link. With --replay it is a master device instead (the
// WAM under an operator's hand): its joints play a recorded trajectory from the first greeting
// on, and Commands move nothing.
#include <arpa/inet.h>
#include <signal.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <thread>

#include "../teleop_kin/number_list.hpp"
#include "replay_master_driver.hpp"
#include "sim_slave_driver.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/parameter_table.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/driver/udp_socket.hpp"
#include "teleop/driver/wire_protocol.hpp"
#include "wire_impairment.hpp"

namespace {

namespace wire = teleop::driver::wire;
std::atomic<bool> g_stop{false};

std::int64_t nowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct Options {
  std::string robot_file;
  std::string bind = "127.0.0.1";
  std::uint16_t port = 47100;
  double rate_hz = 1000.0;
  double time_constant_s = teleop::config::SlaveStationConfig{}.time_constant_s;  // as the sim driver's
  std::string start_deg;
  double command_timeout_s = 0.1;
  double duration_s = 0.0;
  std::string command_log;
  std::string impair;
  std::uint32_t session = 0;
  std::string replay_file;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "teleop-robot-sim: a simulated hydraulic arm served over UDP with the wire protocol (docs/drivers.md)"};
  Options o;
  app.add_option("--robot", o.robot_file,
                 "robot file (D-H, limits, initial pose), e.g. config/robots/titan.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--bind", o.bind, "IPv4 address to listen on")->capture_default_str();
  app.add_option("--port", o.port, "UDP port to listen on")->capture_default_str();
  app.add_option("--rate-hz", o.rate_hz, "simulation and State rate")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10000.0));
  const teleop::config::Parameter& time_constant =
      teleop::config::parameter("deployment", "slave_station", "time_constant_s");
  app.add_option("--time-constant-s", o.time_constant_s,
                 "each joint's first-order lag (as slave_station.time_constant_s)")
      ->capture_default_str()
      ->check(CLI::Range(time_constant.min->value, time_constant.max->value));
  app.add_option("--start-deg", o.start_deg,
                 "start joints, comma-separated (default: the robot file's initial_deg)");
  app.add_option("--command-timeout-s", o.command_timeout_s, "no Command for this long: hold the set-point")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 10.0));
  app.add_option("--duration-s", o.duration_s, "exit after this long (0: run until SIGINT/SIGTERM)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--command-log", o.command_log,
                 "append each applied Command: '<mono_ns> <seq> <q1> ... <qN>'");
  app.add_option("--impair", o.impair,
                 "impair the States sent: loss=P,duplicate=P,reorder=P,corrupt=P,late=P,late_ms=MS,seed=N");
  app.add_option("--session", o.session, "session number in every State (default: random)");
  app.add_option("--replay", o.replay_file,
                 "be a master device: play this recorded trajectory (the replay driver's file: CSV columns "
                 "t_ns,seq,q1..qN by name, so a run's master_joint_state.csv plays as it is) from the first "
                 "Hello on, holding its last row; Commands move nothing")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);

  try {
    const teleop::config::RobotConfig robot = teleop::config::loadRobotConfig(o.robot_file);
    const auto n = static_cast<std::uint32_t>(robot.model.jointCount());
    teleop::slave::SimArmSettings arm{robot.initial_q};
    if (!o.start_deg.empty()) {
      std::string error;
      const auto start = teleop::tools::parseNumberList(o.start_deg, error);
      if (!start || start->size() != n)
        throw std::invalid_argument("--start-deg: " +
                                    (start ? std::to_string(n) + " numbers expected" : error));
      for (std::uint32_t j = 0; j < n; ++j) arm.q_start[j] = (*start)[j] * M_PI / 180.0;
    }
    const teleop::robot_sim::ImpairmentSettings impairment_settings =
        teleop::robot_sim::ImpairmentSettings::parse(o.impair);
    teleop::robot_sim::WireImpairment impairment(impairment_settings);
    teleop::slave::SimSlaveDriver sim(robot.model, arm, o.time_constant_s);
    std::unique_ptr<teleop::master::ReplayMasterDriver> device;
    if (!o.replay_file.empty())
      device = std::make_unique<teleop::master::ReplayMasterDriver>(o.replay_file, robot.model);
    teleop::driver::UdpSocket socket(o.bind, o.port);
    std::FILE* command_log = o.command_log.empty() ? nullptr : std::fopen(o.command_log.c_str(), "a");
    if (!o.command_log.empty() && command_log == nullptr)
      throw std::runtime_error("cannot write " + o.command_log);

    wire::State state;
    state.session = o.session != 0 ? o.session : std::random_device{}() | 1u;
    state.joint_count = n;
    teleop::kin::JointVector setpoint = arm.q_start, q(n), qdot(n);
    bool have_peer = false;
    sockaddr_in peer{};
    std::int64_t last_command_ns = 0, last_peer_ns = 0;
    std::uint32_t last_command_sequence = 0;
    std::uint64_t commands = 0, refused = 0, old = 0, states_sent = 0;
    std::uint8_t in[wire::kCommandSize + 1];
    std::uint8_t out[wire::kStateSize];

    ::signal(SIGINT, [](int) { g_stop = true; });
    ::signal(SIGTERM, [](int) { g_stop = true; });
    std::fprintf(stderr, "teleop-robot-sim: %s (%u joints%s) on udp %s:%u, %.0f Hz, session %u\n",
                 robot.model.name().c_str(), n, device ? ", a master device replaying its file" : "",
                 o.bind.c_str(), socket.port(), o.rate_hz, state.session);
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / o.rate_hz));
    const std::int64_t start_ns = nowNs();
    auto next = std::chrono::steady_clock::now();
    std::int64_t previous_ns = nowNs();
    while (!g_stop &&
           (o.duration_s <= 0 || nowNs() - start_ns < static_cast<std::int64_t>(o.duration_s * 1e9))) {
      sockaddr_in from{};
      for (long size; (size = socket.receive(in, sizeof in, from)) >= 0;) {
        wire::Command c;
        if (wire::decode(in, static_cast<std::size_t>(size), c) != wire::Decode::kOk ||
            (c.kind == wire::Kind::kCommand && c.joint_count != n)) {
          ++refused;
          continue;
        }
        // The States go to whoever greeted or commanded last (a restarted station's new port).
        peer = from;
        if (device && !have_peer) device->start(nowNs());  // the operator starts moving
        have_peer = true;
        last_peer_ns = nowNs();
        if (c.kind != wire::Kind::kCommand) {
          last_command_sequence = 0;  // a driver (re)activating: its Commands count from 1 again
          continue;
        }
        if (last_command_sequence != 0 && !wire::newer(c.sequence, last_command_sequence) &&
            nowNs() - last_command_ns < static_cast<std::int64_t>(o.command_timeout_s * 1e9)) {
          ++old;  // an older Command of the same stream
          continue;
        }
        for (std::uint32_t j = 0; j < n; ++j) setpoint[j] = c.position[j];
        last_command_sequence = c.sequence;
        last_command_ns = nowNs();
        state.command_sequence = c.sequence;
        ++commands;
        if (command_log != nullptr) {
          std::fprintf(command_log, "%lld %u", static_cast<long long>(last_command_ns), c.sequence);
          for (std::uint32_t j = 0; j < n; ++j) std::fprintf(command_log, " %.9f", c.position[j]);
          std::fprintf(command_log, "\n");
        }
      }
      const std::int64_t now_ns = nowNs();
      if (device) {
        device->read(now_ns, q, qdot);  // where the operator's hand has the device
      } else {
        // The arm's own watchdog: no Command for command_timeout_s, hold where it is.
        sim.read(q, qdot);
        if (now_ns - last_command_ns > static_cast<std::int64_t>(o.command_timeout_s * 1e9)) setpoint = q;
        sim.command(setpoint, static_cast<double>(now_ns - previous_ns) * 1e-9);
        sim.read(q, qdot);
      }
      previous_ns = now_ns;
      if (have_peer && now_ns - last_peer_ns < 1'000'000'000) {
        ++state.sequence;
        state.robot_stamp_ns = now_ns;
        for (std::uint32_t j = 0; j < n; ++j) {
          state.position[j] = q[j];
          state.velocity[j] = qdot[j];
          state.effort[j] = 0.0;  // the model has no dynamics
        }
        wire::encode(state, out);
        if (impairment_settings.any()) {
          for (const auto& datagram : impairment.apply(out, sizeof out, now_ns))
            socket.sendTo(datagram.data(), datagram.size(), peer);
        } else {
          socket.sendTo(out, sizeof out, peer);
        }
        ++states_sent;
      }
      next += period;
      std::this_thread::sleep_until(next);
      if (std::chrono::steady_clock::now() > next + 10 * period) next = std::chrono::steady_clock::now();
    }
    if (command_log != nullptr) std::fclose(command_log);
    std::fprintf(stderr,
                 "teleop-robot-sim: stopped; %llu commands applied, %llu refused, %llu old; %llu states sent "
                 "(lost %llu, "
                 "duplicated %llu, reordered %llu, corrupted %llu, late %llu)\n",
                 static_cast<unsigned long long>(commands), static_cast<unsigned long long>(refused),
                 static_cast<unsigned long long>(old), static_cast<unsigned long long>(states_sent),
                 static_cast<unsigned long long>(impairment.lost()),
                 static_cast<unsigned long long>(impairment.duplicated()),
                 static_cast<unsigned long long>(impairment.reordered()),
                 static_cast<unsigned long long>(impairment.corrupted()),
                 static_cast<unsigned long long>(impairment.delayed()));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-robot-sim: %s\n", e.what());
    return 1;
  }
}
