// libFuzzer harness: a datagram as the wire driver (teleop_slave_udp) and the robot-side process
// (teleop-robot-sim) take it: wire::decode as a State and as a Command. Invariants: nothing
// crashes; an accepted message has a joint count within 1..16 (a Hello: 0..16) and finite values
// in its joints; encoding it again gives the very bytes that came in (nothing is read but what the
// layout says, nothing is dropped).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "teleop/driver/wire_protocol.hpp"

namespace {

namespace wire = teleop::driver::wire;

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "FINDING: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wire::State state;
  if (wire::decode(data, size, state) == wire::Decode::kOk) {
    if (state.joint_count == 0 || state.joint_count > wire::kMaxJoints) finding("State joint count out of range");
    for (std::uint32_t j = 0; j < state.joint_count; ++j)
      if (!std::isfinite(state.position[j]) || !std::isfinite(state.velocity[j]) || !std::isfinite(state.effort[j]))
        finding("State with a non-finite joint accepted");
    std::uint8_t again[wire::kStateSize];
    wire::encode(state, again);
    if (size != wire::kStateSize || std::memcmp(again, data, size) != 0) finding("State does not encode to its bytes");
  }
  wire::Command command;
  if (wire::decode(data, size, command) == wire::Decode::kOk) {
    if (command.joint_count > wire::kMaxJoints) finding("Command joint count out of range");
    if (command.kind == wire::Kind::kCommand && command.joint_count == 0) finding("Command of no joints accepted");
    for (std::uint32_t j = 0; j < command.joint_count; ++j)
      if (!std::isfinite(command.position[j])) finding("Command with a non-finite set-point accepted");
    std::uint8_t again[wire::kCommandSize];
    wire::encode(command, again);
    if (size != wire::kCommandSize || std::memcmp(again, data, size) != 0) finding("Command does not encode to its bytes");
  }
  return 0;
}
