// libFuzzer harness: a JointState payload as the mapper (master and slave streams) and the
// recorder take it: CDR deserialization, transport::fitsBounds, station::jointsFromMessage for
// the WAM (7) and Titan (6) joint counts, and StreamGuard::check with the decoded fields.
// Invariants: nothing crashes; joints accepted are finite and of the expected count; a sample
// whose payload failed the check is never accepted by the guard.
#include "network_fuzz_support.hpp"
#include "teleop/msg/JointStatePubSubTypes.h"
#include "teleop/station/message_conversions.hpp"
#include "teleop/station/stream_guard.hpp"
#include "teleop/transport/message_bounds.hpp"

namespace {

using teleop::fuzz::findingAbort;

void checkStream(const teleop::msg::JointState& sample, std::int64_t source_time_ns, bool valid) {
  for (const std::uint8_t writer : {1, 2}) {
    teleop::fuzz::fuzzGuard(sample.sequence_number(), source_time_ns, sample.publish_time_ns(), valid, writer);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teleop::msg::JointState sample;
  if (!teleop::fuzz::decodePayload<teleop::msg::JointStatePubSubType>(data, size, sample)) return 0;
  if (!teleop::transport::fitsBounds(sample)) return 0;  // the Subscriber drops it
  if (sample.station_id().size() > teleop::msg::MAX_STATION_NAME) findingAbort("station_id over its bound");
  for (const int joint_count : {6, 7}) {
    teleop::kin::JointVector q;
    const bool valid = teleop::station::jointsFromMessage(sample, joint_count, q);
    if (valid) {
      if (q.size() != joint_count) findingAbort("jointsFromMessage returned the wrong joint count");
      for (int j = 0; j < joint_count; ++j) {
        if (!teleop::fuzz::isFinite(q[j])) findingAbort("jointsFromMessage accepted a non-finite joint");
      }
    }
    checkStream(sample, sample.source_time_ns(), valid);   // master stream (mapper)
    checkStream(sample, sample.publish_time_ns(), valid);  // slave stream: aged by publish time
  }
  return 0;
}
