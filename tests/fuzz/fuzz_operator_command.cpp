// libFuzzer harness: an OperatorCommand payload as the stations take it: CDR deserialization,
// transport::fitsBounds, station::isForStation, and for SET_SCALE the mapper's check of the new
// scale (mapping::validateMappingParams). Invariants: nothing crashes; the kind is one of the
// IDL's values (known issue K2); a scale the mapper accepts is finite and positive.
#include <stdexcept>

#include "network_fuzz_support.hpp"
#include "teleop/mapping/mapping_params.hpp"
#include "teleop/msg/OperatorCommandPubSubTypes.h"
#include "teleop/station/operator_command_filter.hpp"
#include "teleop/transport/message_bounds.hpp"

using teleop::fuzz::findingAbort;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  teleop::msg::OperatorCommand sample;
  if (!teleop::fuzz::decodePayload<teleop::msg::OperatorCommandPubSubType>(data, size, sample)) return 0;
  if (!teleop::transport::fitsBounds(sample)) return 0;
  if (!teleop::fuzz::enumInRange(teleop::fuzz::rawEnum(sample.kind()), teleop::msg::OPERATOR_SET_SCALE, "kind")) return 0;
  if (sample.target_station().size() > teleop::msg::MAX_STATION_NAME) findingAbort("target_station over its bound");
  for (const char* station : {"master", "mapper", "slave"}) {
    if (!teleop::station::isForStation(sample, station, teleop::fuzz::kNowNs)) continue;
    if (sample.kind() != teleop::msg::OPERATOR_SET_SCALE) continue;
    teleop::mapping::MappingParams params;
    params.scale_translation = sample.translation_scale();
    params.scale_rotation = sample.rotation_scale();
    try {
      teleop::mapping::validateMappingParams(params);
    } catch (const std::invalid_argument&) {
      continue;  // refused, as the mapper refuses it
    }
    if (!teleop::fuzz::isFinite(params.scale_translation) || !(params.scale_translation > 0.0) ||
        !teleop::fuzz::isFinite(params.scale_rotation) || !(params.scale_rotation > 0.0)) {
      findingAbort("the mapper would accept a non-finite or non-positive scale");
    }
  }
  return 0;
}
