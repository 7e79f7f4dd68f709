#include "teleop/config/config_node.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config_text.hpp"
#include "number_text.hpp"

namespace teleop::config {
namespace {

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// A value as error messages quote it: short, one line.
std::string quoted(const std::string& text) { return "'" + printable(text) + "'"; }

std::string location(const std::string& file, int line, int column) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

std::string readFileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open file");
  // Read at most one byte more than a config file may have: /dev/zero or a huge file must not
  // fill the memory before loadString refuses it.
  std::string text(kMaxConfigFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(path + ": cannot read file (is it a directory?)");
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > kMaxConfigFileBytes) {
    throw ConfigError(path + ":1:1: file is larger than " + std::to_string(kMaxConfigFileBytes) +
                      " bytes (expected a config file of at most " + std::to_string(kMaxConfigFileBytes) +
                      " bytes)");
  }
  return text;
}

}  // namespace

ConfigNode::ConfigNode(std::unique_ptr<YAML::Node> node, std::string file, std::string key_path, int line,
                       int column)
    : node_(std::move(node)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      line_(line),
      column_(column) {}

ConfigNode::ConfigNode(const ConfigNode& other)
    : node_(std::make_unique<YAML::Node>(*other.node_)),
      file_(other.file_),
      key_path_(other.key_path_),
      line_(other.line_),
      column_(other.column_),
      base_(other.base_) {}

ConfigNode& ConfigNode::operator=(const ConfigNode& other) {
  if (this != &other) {
    node_ = std::make_unique<YAML::Node>(*other.node_);
    file_ = other.file_;
    key_path_ = other.key_path_;
    line_ = other.line_;
    column_ = other.column_;
    base_ = other.base_;
  }
  return *this;
}

ConfigNode::~ConfigNode() = default;

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& file) {
  return loadString(text, file, /*allow_base=*/false);
}

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& file, bool allow_base) {
  if (const std::optional<TextProblem> problem = findTextProblem(text)) {
    throw ConfigError(location(file, problem->line, problem->column) + problem->problem + " (expected " +
                      problem->expected + ")");
  }
  std::unique_ptr<YAML::Node> root;
  try {
    root = std::make_unique<YAML::Node>(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    // ParserException, and DeepRecursion (nesting deeper than yaml-cpp's guard) among them.
    const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
    const int column = e.mark.is_null() ? 1 : e.mark.column + 1;
    throw ConfigError(location(file, line, column) + "invalid YAML: " + printable(e.msg, 200));
  }
  if (!root->IsMap()) {
    throw ConfigError(file + ":1:1: the file must hold a YAML map of keys (it is empty or not a map)");
  }
  const YAML::Mark mark = root->Mark();
  ConfigNode node(std::move(root), file, "", mark.line + 1, mark.column + 1);
  if (!allow_base && node.sets("base"))
    node["base"].fail("names a base file in text that is not a file", "no 'base' key");
  return node;
}

ConfigNode ConfigNode::loadFile(const std::string& path) {
  std::vector<std::string> chain;
  return loadChain(path, chain);
}

// `chain`: the files already on the way down from the file the caller named, to refuse loops.
ConfigNode ConfigNode::loadChain(const std::string& path, std::vector<std::string>& chain) {
  ConfigNode root = loadString(readFileText(path), path, /*allow_base=*/true);
  if (!root.sets("base")) return root;
  const ConfigNode base_key = root["base"];
  const std::string base_path = resolvePath(path, base_key.asString());
  std::error_code ignored;
  chain.push_back(std::filesystem::weakly_canonical(path, ignored).string());
  const std::string canonical_base = std::filesystem::weakly_canonical(base_path, ignored).string();
  if (std::find(chain.begin(), chain.end(), canonical_base) != chain.end()) {
    base_key.fail("'" + base_path + "' is already in the chain of bases (a loop)",
                  "a chain of base files that ends");
  }
  if (static_cast<int>(chain.size()) >= kMaxBaseDepth) {
    base_key.fail("is the " + std::to_string(chain.size() + 1) + "th file of a chain of bases",
                  "at most " + std::to_string(kMaxBaseDepth) + " files in a chain");
  }
  ConfigNode base = [&] {
    try {
      return loadChain(base_path, chain);
    } catch (const ConfigError& e) {
      // The base's own location comes first in its message; say which file asked for it.
      throw ConfigError(std::string(e.what()) + " (the base of " + path + ")");
    }
  }();
  root.node_->remove("base");
  root.base_ = std::make_shared<const ConfigNode>(std::move(base));
  return root;
}

std::string ConfigNode::where() const {
  std::string text = location(file_, line_, column_);
  if (!key_path_.empty()) text += "key '" + key_path_ + "': ";
  return text;
}

void ConfigNode::fail(const std::string& problem, const std::string& expected) const {
  std::string message = where();
  // Loaders quote values into `problem` ("unknown placement '...'"): escaped and capped here so
  // that a value with a newline or of 100,000 characters still gives one short line.
  message += printable(problem, 400);
  if (!expected.empty()) message += " (expected " + printable(expected, 400) + ")";
  throw ConfigError(message);
}

// Lookups go through a const YAML::Node: yaml-cpp's non-const operator[] turns a sequence into a
// map and throws on a scalar.
bool ConfigNode::sets(const std::string& key) const {
  const YAML::Node& node = *node_;
  return node.IsMap() && node[key].IsDefined();
}

bool ConfigNode::has(const std::string& key) const {
  if (sets(key)) return !static_cast<const YAML::Node&>(*node_)[key].IsNull();
  return base_ && base_->has(key);
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
  const YAML::Node& node = *node_;
  if (!node.IsMap()) fail("is not a map", "a map with key '" + key + "'");
  if (!has(key)) {
    ConfigNode where = *this;
    where.key_path_ = childPath(key_path_, key);
    where.fail("missing", "a value for '" + key + "'");
  }
  if (!sets(key)) return (*base_)[key];
  const YAML::Node child = node[key];
  const YAML::Mark mark = child.Mark();
  ConfigNode result(std::make_unique<YAML::Node>(child), file_, childPath(key_path_, key), mark.line + 1,
                    mark.column + 1);
  // A map over a map of the base: the changes of this file to that map.
  if (child.IsMap() && base_ && base_->has(key)) {
    ConfigNode base_child = (*base_)[key];
    if (base_child.node_->IsMap()) result.base_ = std::make_shared<const ConfigNode>(std::move(base_child));
  }
  return result;
}

std::vector<ConfigNode> ConfigNode::elements(size_t min_size, size_t max_size) const {
  if (!node_->IsSequence()) fail("is not a list", "a YAML list");
  const size_t size = node_->size();
  if (size < min_size || size > max_size) {
    std::string expected = min_size == max_size
                               ? std::to_string(min_size)
                               : "between " + std::to_string(min_size) + " and " + std::to_string(max_size);
    fail("has " + std::to_string(size) + " elements", expected + " elements");
  }
  std::vector<ConfigNode> result;
  result.reserve(size);
  const YAML::Node& node = *node_;
  for (size_t i = 0; i < size; ++i) {
    const YAML::Node child = node[i];
    const YAML::Mark mark = child.Mark();
    result.push_back(ConfigNode(std::make_unique<YAML::Node>(child), file_,
                                key_path_ + "[" + std::to_string(i) + "]", mark.line + 1, mark.column + 1));
  }
  return result;
}

void ConfigNode::allowOnlyKeys(std::initializer_list<const char*> keys) const {
  allowOnlyKeys(std::vector<std::string>(keys.begin(), keys.end()));
}

void ConfigNode::allowOnlyKeys(const std::vector<std::string>& keys) const {
  if (!node_->IsMap()) fail("is not a map", "a YAML map");
  std::string list;
  for (const std::string& allowed : keys) list += list.empty() ? allowed : ", " + allowed;
  // Which allowed keys were seen, to refuse duplicates (yaml-cpp keeps both and finds the first).
  std::vector<bool> seen(keys.size(), false);
  for (const auto& entry : *node_) {
    const YAML::Mark mark = entry.first.Mark();
    // A key such as `? [a, b]`, `{a: 1}: 2` or `~: 1` is no name at all.
    if (!entry.first.IsScalar()) {
      ConfigNode where(std::make_unique<YAML::Node>(entry.first), file_, key_path_, mark.line + 1,
                       mark.column + 1);
      where.fail("has a key that is not a plain name", "one of: " + list);
    }
    const std::string& key = entry.first.Scalar();
    size_t index = 0;
    for (const std::string& allowed : keys) {
      if (key == allowed) break;
      ++index;
    }
    ConfigNode where(std::make_unique<YAML::Node>(entry.first), file_, childPath(key_path_, printable(key)),
                     mark.line + 1, mark.column + 1);
    if (index == keys.size()) where.fail("unknown key", "one of: " + list);
    if (seen[index]) where.fail("is given twice", "each key once");
    seen[index] = true;
  }
  if (base_) base_->allowOnlyKeys(keys);
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_->IsMap()) fail("is not a map", "a YAML map");
  // The base's keys in its order, less those this file removes, then this file's new ones.
  std::vector<std::string> result;
  if (base_) {
    for (std::string& key : base_->keys()) {
      if (has(key)) result.push_back(std::move(key));
    }
  }
  for (const auto& entry : *node_) {
    if (!entry.first.IsScalar()) {
      const YAML::Mark mark = entry.first.Mark();
      ConfigNode where(std::make_unique<YAML::Node>(entry.first), file_, key_path_, mark.line + 1,
                       mark.column + 1);
      where.fail("has a key that is not a plain name", "names");
    }
    if (base_ && entry.second.IsNull()) continue;  // removes the base's key
    if (std::find(result.begin(), result.end(), entry.first.Scalar()) == result.end()) {
      result.push_back(entry.first.Scalar());
    }
  }
  return result;
}

std::string ConfigNode::scalarText() const {
  if (!node_->IsScalar()) fail("is not a single value", "a scalar");
  return node_->Scalar();
}

double ConfigNode::asDouble() const {
  const std::string text = scalarText();
  double value = 0.0;
  switch (parseDouble(text, value)) {
    case ParseStatus::kOk:
      return value;
    case ParseStatus::kNotFinite:
      fail("value " + quoted(text) + " is not finite", "a finite number");
    case ParseStatus::kOutOfRange:
      fail("value " + quoted(text) + " is out of range", "a finite number of double range");
    default:
      fail("value " + quoted(text) + " is not a number", "a finite number");
  }
}

double ConfigNode::asDouble(double min, double max) const {
  const double value = asDouble();
  if (value < min || value > max) {
    fail("value " + formatNumber(value) + " is out of range",
         "a number in [" + formatNumber(min) + ", " + formatNumber(max) + "]");
  }
  return value;
}

double ConfigNode::asAngle() const {
  const std::string text = scalarText();
  double value = 0.0;
  switch (parseAngle(text, value)) {
    case ParseStatus::kOk:
      return value;
    case ParseStatus::kDivisionByZero:
      fail("value " + quoted(text) + " divides by zero", "an angle such as pi/2");
    case ParseStatus::kNotFinite:
      fail("value " + quoted(text) + " is not finite", "a finite angle in radians");
    case ParseStatus::kOutOfRange:
      fail("value " + quoted(text) + " is out of range", "a finite angle in radians");
    default:
      fail("value " + quoted(text) + " is not an angle", "radians as a number or an expression like -pi/2");
  }
}

int ConfigNode::asInt(int min, int max) const {
  const std::string text = scalarText();
  long long value = 0;
  const ParseStatus status = parseInteger(text, value);
  const std::string range = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (status == ParseStatus::kOutOfRange) fail("value " + quoted(text) + " is out of range", range);
  if (status != ParseStatus::kOk) fail("value " + quoted(text) + " is not an integer", "an integer");
  if (value < min || value > max) fail("value " + std::to_string(value) + " is out of range", range);
  return static_cast<int>(value);
}

bool ConfigNode::asBool() const {
  const std::string text = scalarText();
  try {
    return node_->as<bool>();
  } catch (const YAML::Exception&) {
    fail("value " + quoted(text) + " is not a boolean", "true or false");
  }
}

std::string ConfigNode::asString() const {
  const std::string text = scalarText();
  if (text.empty()) fail("is empty", "a non-empty string");
  // A "\0" escape in a quoted string: file names and station names end there in C APIs.
  if (text.find('\0') != std::string::npos)
    fail("value " + quoted(text) + " contains a NUL character", "text");
  return text;
}

std::vector<double> ConfigNode::asDoubles(size_t size) const {
  std::vector<double> values;
  for (const ConfigNode& element : elements(size, size)) values.push_back(element.asDouble());
  return values;
}

std::string resolvePath(const std::string& file, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

}  // namespace teleop::config
