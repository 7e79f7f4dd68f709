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
///
/// A file may start from another one: a top-level `base: <path>` (relative to the file) makes
/// every map of the file a set of changes to the same map of the base file, key by key, to any
/// depth. Scalars and lists replace the base's value; `key: ~` removes it. Each value keeps the
/// file that set it, so messages and relative paths refer to that file.
class ConfigNode {
 public:
  /// Parses a file and the chain of files it is based on. Throws ConfigError if one cannot be
  /// read, is not valid YAML, or the chain loops or is deeper than kMaxBaseDepth.
  static ConfigNode loadFile(const std::string& path);
  static constexpr int kMaxBaseDepth = 8;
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

  /// "<file>:<line>:<col>: key '<path>': ", the start of every message about this node.
  std::string where() const;

  /// Throws ConfigError at this node: "<file>:<line>:<col>: <key>: <problem> (expected ...)".
  [[noreturn]] void fail(const std::string& problem, const std::string& expected = "") const;

 private:
  ConfigNode(std::unique_ptr<YAML::Node> node, std::string file, std::string key_path, int line, int column);
  static ConfigNode loadChain(const std::string& path, std::vector<std::string>& chain);
  static ConfigNode loadString(const std::string& text, const std::string& file, bool allow_base);
  std::string scalarText() const;
  /// This map sets `key` (to a value, or to ~ to remove the base's value).
  bool sets(const std::string& key) const;

  std::unique_ptr<YAML::Node> node_;
  std::string file_;
  std::string key_path_;
  int line_ = 0;    ///< 1-based
  int column_ = 0;  ///< 1-based
  /// The same map in the base file (only for maps of a file that has a base).
  std::shared_ptr<const ConfigNode> base_;
};

/// `relative` resolved against the directory of `file` (absolute paths are kept): how a path in
/// a file, a base file's path among them, names another file.
std::string resolvePath(const std::string& file, const std::string& relative);

}  // namespace teleop::config
