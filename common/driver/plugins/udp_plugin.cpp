// Driver plugin "teleop_slave_udp" / "teleop_master_udp" (one source, two names): the slave arm or
// the master device behind a wire (docs/drivers.md "The wire"): a robot-side process
// (teleop-robot-sim, or a lab's arm server) owns the arm or device and speaks the wire protocol
// (teleop/driver/wire_protocol.hpp) over UDP. Params (text):
//   robot: HOST:PORT             the robot process (required)
//   bind: HOST:PORT              this end (default 0.0.0.0:0, any free port)
//   connect_timeout_s: T         activate waits this long for the robot's first State (default 2)
//   heartbeat_s: T               read() greets with a Hello when nothing was sent for this long
//                                (default 0.1): a master device's driver writes no Commands, and the
//                                robot process sends States only to a peer heard within 1 s
// read() takes every State that arrived and keeps the newest of the robot's session (older and
// repeated ones, corrupt ones are counted and dropped); its stamp is when it arrived here, so a
// silent robot shows as a stale measurement. A State of another session (the robot process was
// restarted) is a fault: the operator's RESET activates again and the station starts from the
// arm's new pose. Counters go to stderr when the driver is destroyed.
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "teleop/driver/driver_api.h"
#include "teleop/driver/plugin_support.hpp"
#include "teleop/driver/udp_socket.hpp"
#include "teleop/driver/wire_protocol.hpp"

namespace {

namespace wire = teleop::driver::wire;

using teleop::driver::plugin::guarded;
using teleop::driver::plugin::setError;
constexpr auto nowNs = teleop::driver::plugin::monotonicNs;

struct WireArm {
  std::uint32_t joint_count = 0;
  std::vector<std::pair<std::string, std::string>> params;
  std::string robot_text = "";
  sockaddr_in robot{};
  std::unique_ptr<teleop::driver::UdpSocket> socket;
  double connect_timeout_s = 2.0;
  std::int64_t heartbeat_ns = 100'000'000;
  std::int64_t last_send_ns = 0;
  // The robot's session and the newest State of it.
  bool have_state = false;
  std::uint32_t session = 0;
  wire::State state;
  std::int64_t state_arrival_ns = 0;
  std::uint32_t command_sequence = 0;
  std::uint8_t buffer[wire::kStateSize + 1] = {};
  std::uint8_t out[wire::kCommandSize] = {};
  std::uint64_t states = 0, corrupt = 0, old = 0, foreign = 0, sessions_seen = 0;
  std::uint32_t other_session = 0;  ///< a State of another session arrived (0: none)
};

void splitAddress(const std::string& text, std::string& host, std::uint16_t& port) {
  const std::size_t colon = text.rfind(':');
  char* end = nullptr;
  const long p = colon == std::string::npos ? -1 : std::strtol(text.c_str() + colon + 1, &end, 10);
  if (colon == std::string::npos || end == nullptr || *end != '\0' || p < 0 || p > 65535)
    throw std::runtime_error("'" + text + "' is not HOST:PORT");
  host = text.substr(0, colon);
  port = static_cast<std::uint16_t>(p);
}

// Every waiting datagram; the newest State of the current session kept (`accept_session`: a
// State of any session starts that session, as at activate).
void drain(WireArm& arm, bool accept_session) {
  sockaddr_in from{};
  for (long n; (n = arm.socket->receive(arm.buffer, sizeof arm.buffer, from)) >= 0;) {
    if (from.sin_addr.s_addr != arm.robot.sin_addr.s_addr || from.sin_port != arm.robot.sin_port) {
      ++arm.foreign;  // not the robot's address: ignored
      continue;
    }
    wire::State s;
    if (wire::decode(arm.buffer, static_cast<std::size_t>(n), s) != wire::Decode::kOk) {
      ++arm.corrupt;
      continue;
    }
    if (s.joint_count != arm.joint_count) {
      ++arm.corrupt;
      continue;
    }
    if (!arm.have_state || accept_session) {
      if (!arm.have_state || s.session != arm.session) ++arm.sessions_seen;
      arm.session = s.session;
    } else if (s.session != arm.session) {
      arm.other_session = s.session;
      continue;
    } else if (!wire::newer(s.sequence, arm.state.sequence)) {
      ++arm.old;  // repeated or reordered behind a newer one
      continue;
    }
    arm.state = s;
    arm.have_state = true;
    arm.state_arrival_ns = nowNs();
    accept_session = false;
    ++arm.states;
  }
}

double positiveSeconds(const std::string& key, const std::string& value, double max_s) {
  char* end = nullptr;
  const double seconds = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !(seconds > 0) || seconds > max_s)
    throw std::runtime_error(key + " = '" + value + "': expected a number of seconds in (0, " +
                             std::to_string(max_s) + "]");
  return seconds;
}

bool send(WireArm& arm, const wire::Command& message) {
  wire::encode(message, arm.out);
  if (!arm.socket->sendTo(arm.out, sizeof arm.out, arm.robot)) return false;
  arm.last_send_ns = nowNs();
  return true;
}

teleop_driver* create(const teleop_driver_config* config, char* error) {
  return guarded<teleop_driver*>(error, nullptr, [&] {
    auto* arm = new WireArm;
    arm->joint_count = config->joint_count;
    for (std::uint32_t i = 0; i < config->param_count; ++i)
      arm->params.emplace_back(config->param_keys[i], config->param_values[i]);
    return reinterpret_cast<teleop_driver*>(arm);
  });
}

teleop_driver_result configure(teleop_driver* self, char* error) {
  WireArm& arm = *reinterpret_cast<WireArm*>(self);
  return guarded(error, TELEOP_DRIVER_ERROR, [&] {
    std::string bind_text = "0.0.0.0:0";
    for (const auto& [key, value] : arm.params) {
      if (key == "robot") {
        arm.robot_text = value;
      } else if (key == "bind") {
        bind_text = value;
      } else if (key == "connect_timeout_s") {
        arm.connect_timeout_s = positiveSeconds(key, value, 60.0);
      } else if (key == "heartbeat_s") {
        arm.heartbeat_ns = static_cast<std::int64_t>(positiveSeconds(key, value, 0.5) * 1e9);
      } else {
        throw std::runtime_error("unknown param " + key + " (robot, bind, connect_timeout_s, heartbeat_s)");
      }
    }
    if (arm.robot_text.empty())
      throw std::runtime_error("no robot param (robot: HOST:PORT of the robot process)");
    std::string host;
    std::uint16_t port = 0;
    splitAddress(arm.robot_text, host, port);
    arm.robot = teleop::driver::UdpSocket::address(host, port);
    splitAddress(bind_text, host, port);
    arm.socket = std::make_unique<teleop::driver::UdpSocket>(host, port);
    return TELEOP_DRIVER_OK;
  });
}

teleop_driver_result activate(teleop_driver* self, char* error) {
  WireArm& arm = *reinterpret_cast<WireArm*>(self);
  // Hello until a State arrives: the robot sends its States to whoever greeted it last.
  wire::Command hello;
  hello.kind = wire::Kind::kHello;
  arm.have_state = false;
  arm.other_session = 0;
  const std::int64_t deadline = nowNs() + static_cast<std::int64_t>(arm.connect_timeout_s * 1e9);
  while (nowNs() < deadline) {
    hello.sequence = ++arm.command_sequence;
    send(arm, hello);
    arm.socket->waitReadable(20);
    drain(arm, true);
    if (arm.have_state) {
      if (arm.state.fault != 0) {
        setError(error,
                 "the robot at " + arm.robot_text + " reports fault " + std::to_string(arm.state.fault));
        return TELEOP_DRIVER_ERROR;
      }
      return TELEOP_DRIVER_OK;
    }
  }
  setError(error, "no State of " + std::to_string(arm.joint_count) + " joints from the robot at " +
                      arm.robot_text + " within " + std::to_string(arm.connect_timeout_s) +
                      " s (is the robot process running?)");
  return TELEOP_DRIVER_ERROR;
}

teleop_driver_result read(teleop_driver* self, std::int64_t, teleop_driver_state* out, char* error) {
  WireArm& arm = *reinterpret_cast<WireArm*>(self);
  if (nowNs() - arm.last_send_ns > arm.heartbeat_ns) {
    wire::Command hello;
    hello.kind = wire::Kind::kHello;
    hello.sequence = ++arm.command_sequence;
    send(arm, hello);
  }
  drain(arm, false);
  if (arm.other_session != 0) {
    setError(error, "the robot process restarted (session " + std::to_string(arm.session) + ", now " +
                        std::to_string(arm.other_session) + "): RESET to start from where the arm is");
    return TELEOP_DRIVER_ERROR;
  }
  out->stamp_ns = arm.state_arrival_ns;  // when it came: a silent robot reads as stale
  out->joint_count = arm.state.joint_count;
  for (std::uint32_t j = 0; j < arm.joint_count; ++j) {
    out->position[j] = arm.state.position[j];
    out->velocity[j] = arm.state.velocity[j];
    out->effort[j] = arm.state.effort[j];
  }
  out->fault = arm.state.fault;
  out->flags = 0;
  if (arm.state.fault != 0) setError(error, "the robot reports fault " + std::to_string(arm.state.fault));
  return TELEOP_DRIVER_OK;
}

teleop_driver_result write(teleop_driver* self, const teleop_driver_command* command, char* error) {
  WireArm& arm = *reinterpret_cast<WireArm*>(self);
  wire::Command c;
  c.kind = wire::Kind::kCommand;
  c.sequence = ++arm.command_sequence;
  c.joint_count = command->joint_count;
  for (std::uint32_t j = 0; j < command->joint_count && j < wire::kMaxJoints; ++j)
    c.position[j] = command->position[j];
  c.dt_s = command->dt_s;
  if (!send(arm, c)) {
    setError(error, "cannot send to the robot at " + arm.robot_text);
    return TELEOP_DRIVER_ERROR;
  }
  return TELEOP_DRIVER_OK;
}

teleop_driver_result deactivate(teleop_driver*, char*) {
  return TELEOP_DRIVER_OK;
}  // the robot holds on silence
void onError(teleop_driver*) {}
void destroy(teleop_driver* self) {
  auto* arm = reinterpret_cast<WireArm*>(self);
  std::fprintf(
      stderr,
      "udp driver (robot %s): %llu states taken, %llu corrupt, %llu old or repeated, %llu from other "
      "addresses, %llu robot sessions\n",
      arm->robot_text.c_str(), static_cast<unsigned long long>(arm->states),
      static_cast<unsigned long long>(arm->corrupt), static_cast<unsigned long long>(arm->old),
      static_cast<unsigned long long>(arm->foreign), static_cast<unsigned long long>(arm->sessions_seen));
  delete arm;
}

}  // namespace

extern "C" const teleop_driver_api* teleop_driver_entry(uint32_t host_abi_version) {
  static const teleop_driver_api api = {TELEOP_DRIVER_ABI_VERSION,
                                        "udp",
                                        TELEOP_DRIVER_MODE_POSITION,
                                        create,
                                        configure,
                                        activate,
                                        read,
                                        write,
                                        deactivate,
                                        onError,
                                        destroy,
                                        nullptr};
  return host_abi_version == TELEOP_DRIVER_ABI_VERSION ? &api : nullptr;
}
