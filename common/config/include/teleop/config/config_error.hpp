#pragma once
#include <stdexcept>
#include <string>

namespace teleop::config {

/// A configuration file could not be used. what() is one line:
/// "<file>:<line>:<column>: <key>: <problem> (expected <what>)".
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace teleop::config
