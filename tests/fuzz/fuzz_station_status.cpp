// libFuzzer harness: a StationStatus payload as the mapper, teleopctl and the recorder take it:
// CDR deserialization, transport::fitsBounds, then the fields they read (state, solver status,
// command result, station name, message, command note). Invariants: nothing crashes; the enums are IDL values (known issue K2);
// the strings respect their bounds.
#include "network_fuzz_support.hpp"
#include "teleop/msg/StationStatusPubSubTypes.h"
#include "teleop/transport/message_bounds.hpp"

using teleop::fuzz::findingAbort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teleop::msg::StationStatus sample;
  if (!teleop::fuzz::decodePayload<teleop::msg::StationStatusPubSubType>(data, size, sample)) return 0;
  if (!teleop::transport::fitsBounds(sample)) return 0;
  if (!teleop::fuzz::enumInRange(teleop::fuzz::rawEnum(sample.state()), teleop::msg::STATION_FAULT, "state")) return 0;
  if (!teleop::fuzz::enumInRange(teleop::fuzz::rawEnum(sample.solver_status()), teleop::msg::SOLVER_AT_JOINT_LIMIT,
                                 "solver_status")) {
    return 0;
  }
  if (!teleop::fuzz::enumInRange(teleop::fuzz::rawEnum(sample.command_result()), teleop::msg::COMMAND_REFUSED,
                                 "command_result")) {
    return 0;
  }
  if (sample.station_name().size() > teleop::msg::MAX_STATION_NAME) findingAbort("station_name over its bound");
  if (sample.message().size() > 128) findingAbort("message over its bound");
  if (sample.command_note().size() > 64) findingAbort("command_note over its bound");
  // The mapper's test of a slave status (mapper_node.cpp, handleSlaveStatus).
  const bool holding = sample.state() == teleop::msg::STATION_HOLDING && sample.station_name().to_string() == "slave";
  (void)holding;
  return 0;
}
