// What a station does with bytes no honest writer sends: the type support refuses a payload
// whose CDR encapsulation Fast CDR rejects (it throws, and an exception on a reception thread
// would end the station), and fitsBounds refuses enum values outside the IDL. The inputs are
// the fuzzers' reproducers (tests/fuzz/crashes).
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "teleop/msg/JointStatePubSubTypes.h"
#include "teleop/msg/OperatorCommandPubSubTypes.h"
#include "teleop/transport/message_bounds.hpp"
#include "teleop/transport/message_traits.hpp"

namespace teleop::transport {
namespace {

std::vector<unsigned char> reproducer(const std::string& name) {
  std::ifstream in(std::string(TELEOP_SOURCE_DIR) + "/tests/fuzz/crashes/" + name, std::ios::binary);
  EXPECT_TRUE(in) << name;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class T>
bool decode(const std::vector<unsigned char>& bytes, T& sample) {
  typename MessageTraits<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &sample);
}

TEST(SafePubSubType, AnUnknownEncapsulationIsRefusedNotThrown) {
  const std::vector<unsigned char> bytes = reproducer("fuzz_joint_state/k1_encapsulation_kind_7.bin");
  ASSERT_GT(bytes.size(), 4u);
  // The generated type support alone lets Fast CDR's exception out.
  msg::JointStatePubSubType generated;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  msg::JointState sample;
  EXPECT_ANY_THROW(generated.deserialize(&payload, &sample));
  // The stations' type support refuses it.
  EXPECT_NO_THROW(EXPECT_FALSE(decode(bytes, sample)));
  // A well-formed payload still decodes: the same bytes with a known encapsulation (CDR LE).
  std::vector<unsigned char> fixed = bytes;
  fixed[1] = 0x01;
  EXPECT_TRUE(decode(fixed, sample));
}

TEST(FitsBounds, EnumValuesOutsideTheIdlAreRefused) {
  msg::OperatorCommand command;
  ASSERT_TRUE(decode(reproducer("fuzz_operator_command/k2_kind_1000.bin"), command));
  EXPECT_EQ(rawEnumValue(command.kind()), 1000u);
  EXPECT_FALSE(fitsBounds(command));
  command.kind(msg::OPERATOR_SET_SCALE);
  EXPECT_TRUE(fitsBounds(command));
  msg::StationStatus status;
  EXPECT_TRUE(fitsBounds(status));
  status.state(static_cast<msg::StationState>(6));
  EXPECT_FALSE(fitsBounds(status));
  status.state(msg::STATION_IDLE);
  status.command_result(msg::COMMAND_REFUSED);
  EXPECT_TRUE(fitsBounds(status));
  status.command_result(static_cast<msg::CommandResult>(4));  // no such result: a forged or broken acknowledgement
  EXPECT_FALSE(fitsBounds(status));
}

}  // namespace
}  // namespace teleop::transport
