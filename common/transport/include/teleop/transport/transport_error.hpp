#pragma once
#include <stdexcept>
#include <string>

namespace teleop::transport {

/// Set-up failure of the transport layer (profiles file, profile name, entity creation). The
/// message names the file, profile, topic or domain involved. Never thrown by write() or take().
class TransportError : public std::runtime_error {
 public:
  explicit TransportError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace teleop::transport
