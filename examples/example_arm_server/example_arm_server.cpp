// An example robot-side arm server, built outside the project's tree against the installed
// package: the skeleton of the process a lab runs beside its arm's controller (for example one
// that links a GPL vendor library the stations must not link), driven by the slave station's
// teleop_slave_udp plugin over the wire protocol (docs/drivers.md "The wire").
//
//   example_arm_server ROBOT_FILE PORT [SECONDS]
//
// It reads the robot file with the project's config reader (teleop::config), serves States at
// 1 kHz to whoever sent the last Command or Hello (teleop::driver_wire), moves its "arm" toward
// each Command's set-point within the robot file's velocity limits (where a lab calls its
// controller instead), holds when Commands stop for 0.1 s, and prints the EE position by the
// project's forward kinematics (teleop::kinematics) at start and stop.
#include <signal.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "teleop/config/robot_config.hpp"
#include "teleop/driver/udp_socket.hpp"
#include "teleop/driver/wire_protocol.hpp"
#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"

namespace {

namespace wire = teleop::driver::wire;

volatile sig_atomic_t g_stop = 0;
void requestStop(int) { g_stop = 1; }

std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void printEe(const char* when, const teleop::config::RobotConfig& robot, const teleop::kin::JointVector& q) {
  teleop::kin::ChainData data(robot.model);
  teleop::kin::forwardKinematics(robot.model, q, data);
  const auto p = data.base_T_ee().translation();
  std::printf("example_arm_server: %s, EE at (%.4f, %.4f, %.4f) m in the base frame\n", when, p.x(), p.y(),
              p.z());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: example_arm_server ROBOT_FILE PORT [SECONDS]\n");
    return argc < 3 ? 2 : 0;
  }
  try {
    const teleop::config::RobotConfig robot = teleop::config::loadRobotConfig(argv[1]);
    const auto port = static_cast<std::uint16_t>(std::atoi(argv[2]));
    const double seconds = argc > 3 ? std::atof(argv[3]) : 1e9;
    const auto n = static_cast<std::uint32_t>(robot.model.jointCount());
    signal(SIGINT, requestStop);  // SIGINT / SIGTERM: stop and say where the arm is
    signal(SIGTERM, requestStop);
    teleop::driver::UdpSocket socket("127.0.0.1", port);

    teleop::kin::JointVector q = robot.initial_q, q_target = robot.initial_q;
    printEe("start", robot, q);
    wire::State state;
    state.session = std::random_device{}() | 1u;
    state.joint_count = n;
    bool have_peer = false;
    sockaddr_in peer{};
    std::uint8_t in[wire::kCommandSize + 1], out[wire::kStateSize];
    const std::int64_t start_ns = monotonicNs(), period_ns = 1'000'000;
    std::int64_t next_ns = start_ns, last_command_ns = 0;
    std::uint64_t commands = 0, refused = 0;
    while (!g_stop && monotonicNs() - start_ns < static_cast<std::int64_t>(seconds * 1e9)) {
      sockaddr_in from{};
      for (long size; (size = socket.receive(in, sizeof in, from)) >= 0;) {
        wire::Command command;
        if (wire::decode(in, static_cast<std::size_t>(size), command) != wire::Decode::kOk ||
            (command.kind == wire::Kind::kCommand && command.joint_count != n)) {
          ++refused;  // never a set-point from a datagram that is not a whole, valid Command
          continue;
        }
        peer = from;
        have_peer = true;
        if (command.kind != wire::Kind::kCommand) continue;
        for (std::uint32_t j = 0; j < n; ++j) q_target[j] = command.position[j];
        state.command_sequence = command.sequence;
        last_command_ns = monotonicNs();
        ++commands;
      }
      // The arm: toward the set-point within its velocity limits; it holds when Commands stop
      // (its own watchdog). A lab's server sends the set-point to its controller here.
      const bool commanded = last_command_ns != 0 && monotonicNs() - last_command_ns < 100'000'000;
      for (std::uint32_t j = 0; j < n; ++j) {
        const double step = robot.model.limits(static_cast<int>(j)).velocity_max * 1e-3;
        const double previous = q[j];
        if (commanded) q[j] += std::clamp(q_target[j] - q[j], -step, step);
        state.position[j] = q[j];
        state.velocity[j] = (q[j] - previous) * 1e3;
        state.effort[j] = 0.0;
      }
      if (have_peer) {
        ++state.sequence;
        state.robot_stamp_ns = monotonicNs();
        wire::encode(state, out);
        socket.sendTo(out, sizeof out, peer);
      }
      next_ns += period_ns;
      const timespec wake{static_cast<time_t>(next_ns / 1'000'000'000),
                          static_cast<long>(next_ns % 1'000'000'000)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
    }
    printEe("stop", robot, q);
    std::printf("example_arm_server: %llu commands applied, %llu datagrams refused\n",
                static_cast<unsigned long long>(commands), static_cast<unsigned long long>(refused));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_arm_server: %s\n", e.what());
    return 1;
  }
}
