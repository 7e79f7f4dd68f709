// The wire protocol's codec (common/driver/wire_protocol): round trips, and every defect of a
// datagram refused (size, magic, version, kind, CRC, joint count, non-finite values); a corrupt
// byte anywhere is caught by the CRC.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "teleop/driver/wire_protocol.hpp"

namespace teleop::driver::wire {
namespace {

State sampleState() {
  State s;
  s.sequence = 41;
  s.session = 0xBEEF;
  s.command_sequence = 40;
  s.robot_stamp_ns = 123456789012345;
  s.joint_count = 6;
  for (std::uint32_t j = 0; j < 6; ++j) {
    s.position[j] = 0.1 * j - 0.3;
    s.velocity[j] = -0.01 * j;
    s.effort[j] = 5.0 * j;
  }
  s.fault = 0;
  return s;
}

TEST(WireProtocol, Crc32IsZlibs) {
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc32(text, sizeof text), 0xCBF43926u);  // the standard check value
}

TEST(WireProtocol, StateAndCommandRoundTrip) {
  std::vector<std::uint8_t> buffer(kStateSize);
  encode(sampleState(), buffer.data());
  State s;
  ASSERT_EQ(decode(buffer.data(), buffer.size(), s), Decode::kOk);
  EXPECT_EQ(s.sequence, 41u);
  EXPECT_EQ(s.session, 0xBEEFu);
  EXPECT_EQ(s.robot_stamp_ns, 123456789012345);
  EXPECT_DOUBLE_EQ(s.position[5], 0.2);
  EXPECT_DOUBLE_EQ(s.effort[2], 10.0);

  Command c;
  c.sequence = 7;
  c.joint_count = 6;
  c.position[3] = -1.25;
  c.dt_s = 0.01;
  std::vector<std::uint8_t> out(kCommandSize);
  encode(c, out.data());
  Command d;
  ASSERT_EQ(decode(out.data(), out.size(), d), Decode::kOk);
  EXPECT_EQ(d.kind, Kind::kCommand);
  EXPECT_EQ(d.sequence, 7u);
  EXPECT_DOUBLE_EQ(d.position[3], -1.25);
  EXPECT_DOUBLE_EQ(d.dt_s, 0.01);
}

TEST(WireProtocol, EveryFlippedByteIsRefused) {
  std::vector<std::uint8_t> good(kStateSize);
  encode(sampleState(), good.data());
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::vector<std::uint8_t> bad = good;
    bad[i] ^= 0x5A;
    State s;
    EXPECT_NE(decode(bad.data(), bad.size(), s), Decode::kOk) << "byte " << i;
  }
}

TEST(WireProtocol, RefusesEachDefectByName) {
  std::vector<std::uint8_t> buffer(kStateSize);
  State s;
  encode(sampleState(), buffer.data());
  EXPECT_EQ(decode(buffer.data(), buffer.size() - 1, s), Decode::kWrongSize);
  std::vector<std::uint8_t> command(kCommandSize);
  encode(Command{Kind::kCommand, 1, 6, {}, 0.01}, command.data());
  EXPECT_EQ(decode(command.data(), command.size(), s), Decode::kWrongSize) << "a Command is no State";

  State nan_state = sampleState();
  nan_state.position[1] = std::nan("");
  encode(nan_state, buffer.data());
  EXPECT_EQ(decode(buffer.data(), buffer.size(), s), Decode::kNonFinite);

  State too_many = sampleState();
  too_many.joint_count = kMaxJoints + 1;
  encode(too_many, buffer.data());
  EXPECT_EQ(decode(buffer.data(), buffer.size(), s), Decode::kBadJointCount);

  encode(sampleState(), buffer.data());
  buffer[4] = 9;  // version 9, CRC made to match: refused for the version, not the CRC
  const std::uint32_t crc = crc32(buffer.data(), kStateSize - 4);
  for (int i = 0; i < 4; ++i) buffer[kStateSize - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  EXPECT_EQ(decode(buffer.data(), buffer.size(), s), Decode::kWrongVersion);
}

TEST(WireProtocol, SequenceOrderWraps) {
  EXPECT_TRUE(newer(2, 1));
  EXPECT_FALSE(newer(1, 2));
  EXPECT_FALSE(newer(5, 5));
  EXPECT_TRUE(newer(3, 0xFFFFFFF0u));
}

}  // namespace
}  // namespace teleop::driver::wire

namespace teleop::driver::wire {
namespace {
// docs/drivers.md gives these sizes; a change of the layout must change the docs and the version.
static_assert(kCommandSize == 156);
static_assert(kStateSize == 424);
}  // namespace
}  // namespace teleop::driver::wire
