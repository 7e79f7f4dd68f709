#include "teleop/config/config_node.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace teleop::config {
namespace {

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

ConfigNode::ConfigNode(std::unique_ptr<YAML::Node> node, std::string file, std::string key_path, int line,
                       int column)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)), line_(line), column_(column) {}

ConfigNode::ConfigNode(const ConfigNode& other)
    : node_(std::make_unique<YAML::Node>(*other.node_)),
      file_(other.file_),
      key_path_(other.key_path_),
      line_(other.line_),
      column_(other.column_) {}

ConfigNode& ConfigNode::operator=(const ConfigNode& other) {
  if (this != &other) {
    node_ = std::make_unique<YAML::Node>(*other.node_);
    file_ = other.file_;
    key_path_ = other.key_path_;
    line_ = other.line_;
    column_ = other.column_;
  }
  return *this;
}

ConfigNode::~ConfigNode() = default;

ConfigNode ConfigNode::loadString(const std::string& text, const std::string& file) {
  try {
    auto root = std::make_unique<YAML::Node>(YAML::Load(text));
    if (!root->IsMap()) {
      throw ConfigError(file + ":1:1: the file must hold a YAML map of keys (it is empty or not a map)");
    }
    const YAML::Mark mark = root->Mark();
    return ConfigNode(std::move(root), file, "", mark.line + 1, mark.column + 1);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": invalid YAML: " + e.msg);
  }
}

ConfigNode ConfigNode::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return loadString(text.str(), path);
}

void ConfigNode::fail(const std::string& problem, const std::string& expected) const {
  std::string message = file_ + ":" + std::to_string(line_) + ":" + std::to_string(column_) + ": ";
  if (!key_path_.empty()) message += "key '" + key_path_ + "': ";
  message += problem;
  if (!expected.empty()) message += " (expected " + expected + ")";
  throw ConfigError(message);
}

bool ConfigNode::has(const std::string& key) const {
  return node_->IsMap() && (*node_)[key].IsDefined() && !(*node_)[key].IsNull();
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (!node_->IsMap()) fail("is not a map", "a map with key '" + key + "'");
  const YAML::Node child = (*node_)[key];
  if (!child.IsDefined() || child.IsNull()) {
    ConfigNode where = *this;
    where.key_path_ = childPath(key_path_, key);
    where.fail("missing", "a value for '" + key + "'");
  }
  const YAML::Mark mark = child.Mark();
  return ConfigNode(std::make_unique<YAML::Node>(child), file_, childPath(key_path_, key), mark.line + 1,
                    mark.column + 1);
}

std::vector<ConfigNode> ConfigNode::elements(size_t min_size, size_t max_size) const {
  if (!node_->IsSequence()) fail("is not a list", "a YAML list");
  const size_t size = node_->size();
  if (size < min_size || size > max_size) {
    std::string expected = min_size == max_size ? std::to_string(min_size)
                                                : "between " + std::to_string(min_size) + " and " +
                                                      std::to_string(max_size);
    fail("has " + std::to_string(size) + " elements", expected + " elements");
  }
  std::vector<ConfigNode> result;
  result.reserve(size);
  for (size_t i = 0; i < size; ++i) {
    const YAML::Node child = (*node_)[i];
    const YAML::Mark mark = child.Mark();
    result.push_back(ConfigNode(std::make_unique<YAML::Node>(child), file_,
                                key_path_ + "[" + std::to_string(i) + "]", mark.line + 1, mark.column + 1));
  }
  return result;
}

void ConfigNode::allowOnlyKeys(std::initializer_list<const char*> keys) const {
  if (!node_->IsMap()) fail("is not a map", "a YAML map");
  for (const auto& entry : *node_) {
    const std::string key = entry.first.as<std::string>();
    bool known = false;
    std::string list;
    for (const char* allowed : keys) {
      known = known || key == allowed;
      list += list.empty() ? allowed : std::string(", ") + allowed;
    }
    if (!known) {
      const YAML::Mark mark = entry.first.Mark();
      ConfigNode where(std::make_unique<YAML::Node>(entry.first), file_, childPath(key_path_, key), mark.line + 1,
                       mark.column + 1);
      where.fail("unknown key", "one of: " + list);
    }
  }
}

std::string ConfigNode::scalarText() const {
  if (!node_->IsScalar()) fail("is not a single value", "a scalar");
  return node_->Scalar();
}

double ConfigNode::asDouble() const {
  const std::string text = scalarText();
  double value = 0.0;
  try {
    value = node_->as<double>();
  } catch (const YAML::Exception&) {
    fail("value '" + text + "' is not a number", "a finite number");
  }
  if (!std::isfinite(value)) fail("value '" + text + "' is not finite", "a finite number");
  return value;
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
  // [sign] [coefficient [*]] pi [/ denominator]
  static const std::regex pi_expression(R"(^\s*([+-])?\s*(?:(\d+(?:\.\d*)?)\s*\*?\s*)?pi\s*(?:/\s*(\d+(?:\.\d*)?))?\s*$)");
  std::smatch match;
  if (std::regex_match(text, match, pi_expression)) {
    double value = M_PI;
    if (match[2].matched) value *= std::stod(match[2].str());
    if (match[3].matched) {
      const double denominator = std::stod(match[3].str());
      if (denominator == 0.0) fail("value '" + text + "' divides by zero", "an angle such as pi/2");
      value /= denominator;
    }
    if (match[1].matched && match[1].str() == "-") value = -value;
    return value;
  }
  double value = 0.0;
  try {
    value = node_->as<double>();
  } catch (const YAML::Exception&) {
    fail("value '" + text + "' is not an angle", "radians as a number or an expression like -pi/2");
  }
  if (!std::isfinite(value)) fail("value '" + text + "' is not finite", "a finite angle in radians");
  return value;
}

int ConfigNode::asInt(int min, int max) const {
  const std::string text = scalarText();
  int value = 0;
  try {
    value = node_->as<int>();
  } catch (const YAML::Exception&) {
    fail("value '" + text + "' is not an integer", "an integer");
  }
  if (value < min || value > max) {
    fail("value " + std::to_string(value) + " is out of range",
         "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

bool ConfigNode::asBool() const {
  const std::string text = scalarText();
  try {
    return node_->as<bool>();
  } catch (const YAML::Exception&) {
    fail("value '" + text + "' is not a boolean", "true or false");
  }
}

std::string ConfigNode::asString() const {
  const std::string text = scalarText();
  if (text.empty()) fail("is empty", "a non-empty string");
  return text;
}

std::vector<double> ConfigNode::asDoubles(size_t size) const {
  std::vector<double> values;
  for (const ConfigNode& element : elements(size, size)) values.push_back(element.asDouble());
  return values;
}

double ConfigNode::getDouble(const std::string& key, double fallback, double min, double max) const {
  return has(key) ? (*this)[key].asDouble(min, max) : fallback;
}

int ConfigNode::getInt(const std::string& key, int fallback, int min, int max) const {
  return has(key) ? (*this)[key].asInt(min, max) : fallback;
}

bool ConfigNode::getBool(const std::string& key, bool fallback) const {
  return has(key) ? (*this)[key].asBool() : fallback;
}

std::string ConfigNode::getString(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].asString() : fallback;
}

}  // namespace teleop::config
