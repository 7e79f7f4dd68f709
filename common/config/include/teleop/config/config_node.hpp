#pragma once
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "teleop/config/config_error.hpp"

namespace YAML {
class Node;
}

namespace teleop::config {

/// A YAML node that knows where it came from (file, line, key path), so every error it raises
/// names them. Readers check type, range and finiteness; all failures throw ConfigError.
/// Set-up only: nothing here belongs in a control loop.
class ConfigNode {
 public:
  /// Parses a file. Throws ConfigError if it cannot be read or is not valid YAML.
  static ConfigNode loadFile(const std::string& path);
  /// Parses text (for tests); `file` names it in messages.
  static ConfigNode loadString(const std::string& text, const std::string& file);

  ConfigNode(const ConfigNode& other);
  ConfigNode& operator=(const ConfigNode& other);
  ~ConfigNode();

  const std::string& file() const { return file_; }
  bool has(const std::string& key) const;

  /// Required member of a map.
  ConfigNode operator[](const std::string& key) const;
  /// The keys of a map, in file order (each must be a plain name).
  std::vector<std::string> keys() const;
  /// Elements of a sequence, with a size check.
  std::vector<ConfigNode> elements(size_t min_size = 0, size_t max_size = static_cast<size_t>(-1)) const;
  /// Fails on any key of this map that is not listed (catches typos such as 'dampng').
  void allowOnlyKeys(std::initializer_list<const char*> keys) const;
  void allowOnlyKeys(const std::vector<std::string>& keys) const;

  double asDouble() const;
  double asDouble(double min, double max) const;
  /// Radians as a number or an expression of pi: "pi/2", "-pi/2", "2*pi/3".
  double asAngle() const;
  int asInt(int min, int max) const;
  bool asBool() const;
  std::string asString() const;
  std::vector<double> asDoubles(size_t size) const;

  /// Optional members with defaults.
  double getDouble(const std::string& key, double fallback, double min, double max) const;
  int getInt(const std::string& key, int fallback, int min, int max) const;
  bool getBool(const std::string& key, bool fallback) const;
  std::string getString(const std::string& key, const std::string& fallback) const;

  /// "<file>:<line>:<col>: key '<path>': ", the start of every message about this node.
  std::string where() const;

  /// Throws ConfigError at this node: "<file>:<line>:<col>: <key>: <problem> (expected ...)".
  [[noreturn]] void fail(const std::string& problem, const std::string& expected = "") const;

 private:
  ConfigNode(std::unique_ptr<YAML::Node> node, std::string file, std::string key_path, int line, int column);
  std::string scalarText() const;

  std::unique_ptr<YAML::Node> node_;
  std::string file_;
  std::string key_path_;
  int line_ = 0;    ///< 1-based
  int column_ = 0;  ///< 1-based
};

}  // namespace teleop::config
