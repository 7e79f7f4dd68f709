#include "teleop/transport/sample_origin.hpp"

#include <cstdio>

namespace teleop::transport {

std::string toString(const std::array<std::uint8_t, 16>& guid) {
  std::string text;
  text.reserve(48);
  char octet[4];
  for (std::size_t i = 0; i < guid.size(); ++i) {
    std::snprintf(octet, sizeof octet, "%02x", guid[i]);
    if (i == 12) {
      text += '|';
    } else if (i > 0) {
      text += '.';
    }
    text += octet;
  }
  return text;
}

}  // namespace teleop::transport
