#pragma once
#include <stdexcept>
#include <string>

namespace teleop::config {

/// A configuration file could not be used. what() is one line:
/// "<file>:<line>:<column>: key '<key>': <problem> (expected <what>)".
///
/// The one root of configuration errors is std::invalid_argument: the params structs' validate()
/// (ik, mapping, kinematics) throw it naming the field, and the config layer, which knows the file,
/// rethrows it as this subclass naming file, line and key. `catch (const std::invalid_argument&)`
/// therefore catches every bad-parameter error at set-up.
class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace teleop::config
