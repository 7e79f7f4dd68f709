#pragma once
#include <Eigen/Core>
#include <array>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "teleop/config/config_node.hpp"
#include "teleop/config/parameter.hpp"

namespace teleop::config {

/// Reads one map of a config file by its declared section (parameter_table.cpp): refuses keys
/// the section does not declare (naming the ones it does) and keys given twice; each read checks
/// the value's type and declared bounds, and leaves the target untouched (the default) when an
/// optional key is absent. Every error is one line: "file:line:col: key 'path': value V is ...
/// (expected ...)". Set-up only.
class ParameterReader {
 public:
  ParameterReader(const ConfigNode& node, const std::string& file, const std::string& path);

  const ConfigNode& node() const { return node_; }
  const ParameterSection& section() const { return section_; }
  bool has(const std::string& key) const;
  /// The node of a declared key (ConfigError "missing" when absent).
  ConfigNode operator[](const std::string& key) const;

  void read(const std::string& key, double& value) const;
  void read(const std::string& key, int& value) const;
  void read(const std::string& key, std::uint32_t& value) const;
  void read(const std::string& key, bool& value) const;
  /// kText, kChoice (one of the declared words) or kFile (resolved against the file, must exist).
  void read(const std::string& key, std::string& value) const;
  /// A duration written in seconds.
  void read(const std::string& key, std::chrono::nanoseconds& value) const;
  void read(const std::string& key, Eigen::Vector3d& value) const;
  void read(const std::string& key, std::array<double, 3>& value) const;
  /// A key in degrees (unit "deg") into a field in radians.
  void readDegrees(const std::string& key, double& radians) const;

  /// Reads every key the table binds to a field of `target` (the struct the section fills):
  /// type, bounds and default handling as read() does. Keys the table does not bind are left
  /// to the section's reader.
  template <class S>
  void readDeclared(S& target) const {
    for (const Parameter& p : section_.parameters) {
      if (!p.read_into) continue;
      if (*p.bound_to != typeid(S))
        throw std::logic_error("config key '" + section_.path + "." + p.key + "' is bound to another struct");
      p.read_into(*this, &target);
    }
  }

  /// The value of a required (or present) number / integer / word.
  double number(const std::string& key) const;
  int integer(const std::string& key) const;
  std::string text(const std::string& key) const;

 private:
  /// The declaration of `key`, checked to be of one of the given types (a programming error if not).
  const Parameter& declared(const std::string& key, std::initializer_list<ParameterType> types) const;
  double checkedNumber(const ConfigNode& value, const Parameter& p) const;

  ConfigNode node_;
  const ParameterSection& section_;
};

}  // namespace teleop::config
