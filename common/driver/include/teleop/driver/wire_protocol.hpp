#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

#include "teleop/driver/driver_api.h"

namespace teleop::driver::wire {

/// The UDP protocol between a slave station's wire driver (plugin teleop_slave_udp) and the
/// robot-side process (teleop-robot-sim, or a lab's own arm server), docs/drivers.md "The wire":
/// one datagram per message, little-endian, fixed size, a CRC-32 over everything before it.
///   Command (station -> robot), every control cycle, also the robot's heartbeat;
///   Hello   (station -> robot), while the driver activates, until a State arrives;
///   State   (robot -> station), at the robot's rate, to whoever sent the last Command or Hello.
/// Decoding checks the size, magic, version, kind, joint count, finiteness and CRC; anything else
/// is refused and counted by the caller. Pure, allocation-free.
constexpr std::uint32_t kMagic = 0x54454C57;  // "TELW"
constexpr std::uint16_t kVersion = 1;
constexpr std::uint32_t kMaxJoints = TELEOP_DRIVER_MAX_JOINTS;

enum class Kind : std::uint16_t { kCommand = 1, kHello = 2, kState = 3 };

struct Command {
  Kind kind = Kind::kCommand;  ///< kCommand or kHello (a Hello's positions are unused)
  std::uint32_t sequence = 0;  ///< +1 per message of this sender
  std::uint32_t joint_count = 0;
  std::array<double, kMaxJoints> position{};  ///< [rad] set-point
  double dt_s = 0.0;
};

struct State {
  std::uint32_t sequence = 0;          ///< +1 per State of this robot session
  std::uint32_t session = 0;           ///< chosen at random when the robot process starts
  std::uint32_t command_sequence = 0;  ///< the newest Command applied (0: none yet)
  std::int64_t robot_stamp_ns = 0;     ///< the robot's monotonic clock (not the station's)
  std::uint32_t joint_count = 0;
  std::array<double, kMaxJoints> position{}, velocity{}, effort{};
  std::uint32_t fault = 0;             ///< 0: healthy; else the robot's fault code
};

constexpr std::size_t kCommandSize = 4 + 2 + 2 + 4 + 4 + 8 * kMaxJoints + 8 + 4;
constexpr std::size_t kStateSize = 4 + 2 + 2 + 4 + 4 + 4 + 8 + 4 + 3 * 8 * kMaxJoints + 4 + 4;

enum class Decode { kOk, kWrongSize, kWrongMagic, kWrongVersion, kWrongKind, kBadCrc, kBadJointCount, kNonFinite };
const char* toString(Decode result);

/// The datagram of `command` into `out` (kCommandSize bytes).
void encode(const Command& command, std::uint8_t* out);
void encode(const State& state, std::uint8_t* out);
Decode decode(const std::uint8_t* data, std::size_t size, Command& command);
Decode decode(const std::uint8_t* data, std::size_t size, State& state);

/// CRC-32 (IEEE 802.3, reflected, as zlib's crc32).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size);

/// True when `a` is after `b` in wrapping uint32 sequence order (RFC 1982 style).
inline bool newer(std::uint32_t a, std::uint32_t b) { return static_cast<std::int32_t>(a - b) > 0; }

}  // namespace teleop::driver::wire
