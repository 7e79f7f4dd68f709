// libFuzzer harness: a CartesianCommand payload as the slave station takes it: CDR
// deserialization, transport::fitsBounds, station::commandFromMessage, StreamGuard::check.
// Invariants: nothing crashes; an accepted command has a finite position, a proper rotation and
// a finite twist; a command that failed the payload check is never accepted by the guard.
#include "network_fuzz_support.hpp"
#include "teleop/msg/CartesianCommandPubSubTypes.h"
#include "teleop/station/message_conversions.hpp"
#include "teleop/station/stream_guard.hpp"
#include "teleop/transport/message_bounds.hpp"

using teleop::fuzz::findingAbort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teleop::msg::CartesianCommand sample;
  if (!teleop::fuzz::decodePayload<teleop::msg::CartesianCommandPubSubType>(data, size, sample)) return 0;
  if (!teleop::transport::fitsBounds(sample)) return 0;
  teleop::kin::Transform base_T_target = teleop::kin::Transform::Identity();
  teleop::kin::Twist twist = teleop::kin::Twist::Zero();
  const bool valid = teleop::station::commandFromMessage(sample, base_T_target, twist);
  if (valid) {
    if (!base_T_target.translation().allFinite()) findingAbort("accepted a non-finite target position");
    const Eigen::Matrix3d r = base_T_target.linear();
    if (!r.allFinite() || (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
        std::abs(r.determinant() - 1.0) > 1e-9) {
      findingAbort("accepted a target orientation that is not a rotation");
    }
    if (!twist.allFinite()) findingAbort("accepted a non-finite twist");
  }
  for (const std::uint8_t writer : {1, 2}) {
    teleop::fuzz::fuzzGuard(sample.sequence_number(), sample.source_time_ns(), sample.publish_time_ns(), valid, writer);
  }
  return 0;
}
