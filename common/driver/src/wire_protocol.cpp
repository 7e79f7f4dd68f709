#include "teleop/driver/wire_protocol.hpp"

#include <cmath>
#include <cstring>

namespace teleop::driver::wire {
namespace {

// Little-endian writers and readers (the protocol's byte order, whatever the host's).
struct Writer {
  std::uint8_t* p;
  void u16(std::uint16_t v) {
    for (int i = 0; i < 2; ++i) *p++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) *p++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) *p++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
};

struct Reader {
  const std::uint8_t* p;
  std::uint16_t u16() {
    std::uint16_t v = 0;
    for (int i = 0; i < 2; ++i) v = static_cast<std::uint16_t>(v | (static_cast<std::uint16_t>(*p++) << (8 * i)));
    return v;
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(*p++) << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(*p++) << (8 * i);
    return v;
  }
  double f64() {
    const std::uint64_t bits = u64();
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
};

Decode header(Reader& r, std::size_t size, std::size_t expected, const std::uint8_t* data) {
  if (size != expected) return Decode::kWrongSize;
  if (r.u32() != kMagic) return Decode::kWrongMagic;
  if (r.u16() != kVersion) return Decode::kWrongVersion;
  Reader crc_at{data + expected - 4};
  if (crc_at.u32() != crc32(data, expected - 4)) return Decode::kBadCrc;
  return Decode::kOk;
}

}  // namespace

const char* toString(Decode result) {
  switch (result) {
    case Decode::kOk: return "ok";
    case Decode::kWrongSize: return "wrong size";
    case Decode::kWrongMagic: return "wrong magic";
    case Decode::kWrongVersion: return "wrong version";
    case Decode::kWrongKind: return "wrong kind";
    case Decode::kBadCrc: return "bad CRC";
    case Decode::kBadJointCount: return "bad joint count";
    case Decode::kNonFinite: return "non-finite value";
  }
  return "unknown";
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

void encode(const Command& command, std::uint8_t* out) {
  Writer w{out};
  w.u32(kMagic);
  w.u16(kVersion);
  w.u16(static_cast<std::uint16_t>(command.kind));
  w.u32(command.sequence);
  w.u32(command.joint_count);
  for (double q : command.position) w.f64(q);
  w.f64(command.dt_s);
  w.u32(crc32(out, kCommandSize - 4));
}

void encode(const State& state, std::uint8_t* out) {
  Writer w{out};
  w.u32(kMagic);
  w.u16(kVersion);
  w.u16(static_cast<std::uint16_t>(Kind::kState));
  w.u32(state.sequence);
  w.u32(state.session);
  w.u32(state.command_sequence);
  w.u64(static_cast<std::uint64_t>(state.robot_stamp_ns));
  w.u32(state.joint_count);
  for (double v : state.position) w.f64(v);
  for (double v : state.velocity) w.f64(v);
  for (double v : state.effort) w.f64(v);
  w.u32(state.fault);
  w.u32(crc32(out, kStateSize - 4));
}

Decode decode(const std::uint8_t* data, std::size_t size, Command& command) {
  Reader r{data};
  if (const Decode h = header(r, size, kCommandSize, data); h != Decode::kOk) return h;
  const std::uint16_t kind = r.u16();
  if (kind != static_cast<std::uint16_t>(Kind::kCommand) && kind != static_cast<std::uint16_t>(Kind::kHello))
    return Decode::kWrongKind;
  Command c;
  c.kind = static_cast<Kind>(kind);
  c.sequence = r.u32();
  c.joint_count = r.u32();
  if (c.joint_count > kMaxJoints || (c.kind == Kind::kCommand && c.joint_count == 0)) return Decode::kBadJointCount;
  for (double& q : c.position) q = r.f64();
  c.dt_s = r.f64();
  for (std::uint32_t j = 0; j < c.joint_count; ++j)
    if (!std::isfinite(c.position[j])) return Decode::kNonFinite;
  if (!std::isfinite(c.dt_s)) return Decode::kNonFinite;
  command = c;
  return Decode::kOk;
}

Decode decode(const std::uint8_t* data, std::size_t size, State& state) {
  Reader r{data};
  if (const Decode h = header(r, size, kStateSize, data); h != Decode::kOk) return h;
  if (r.u16() != static_cast<std::uint16_t>(Kind::kState)) return Decode::kWrongKind;
  State s;
  s.sequence = r.u32();
  s.session = r.u32();
  s.command_sequence = r.u32();
  s.robot_stamp_ns = static_cast<std::int64_t>(r.u64());
  s.joint_count = r.u32();
  if (s.joint_count == 0 || s.joint_count > kMaxJoints) return Decode::kBadJointCount;
  for (double& v : s.position) v = r.f64();
  for (double& v : s.velocity) v = r.f64();
  for (double& v : s.effort) v = r.f64();
  s.fault = r.u32();
  for (std::uint32_t j = 0; j < s.joint_count; ++j)
    if (!std::isfinite(s.position[j]) || !std::isfinite(s.velocity[j]) || !std::isfinite(s.effort[j]))
      return Decode::kNonFinite;
  state = s;
  return Decode::kOk;
}

}  // namespace teleop::driver::wire
