#include "teleop/config/parameter_reader.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "config_text.hpp"
#include "number_text.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/parameter_table.hpp"

namespace teleop::config {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

std::vector<std::string> keysOf(const ParameterSection& section) {
  std::vector<std::string> keys;
  for (const Parameter& p : section.parameters) keys.push_back(p.key);
  return keys;
}

}  // namespace

ParameterReader::ParameterReader(const ConfigNode& node, const std::string& file, const std::string& path)
    : node_(node), section_(parameterSection(file, path)) {
  node_.allowOnlyKeys(keysOf(section_));
}

bool ParameterReader::has(const std::string& key) const {
  (void)section_.at(key);
  return node_.has(key);
}

ConfigNode ParameterReader::operator[](const std::string& key) const {
  (void)section_.at(key);
  return node_[key];
}

const Parameter& ParameterReader::declared(const std::string& key,
                                           std::initializer_list<ParameterType> types) const {
  const Parameter& p = section_.at(key);
  for (ParameterType type : types) {
    if (p.type == type) return p;
  }
  throw std::logic_error("config key '" + section_.path + "." + key +
                         "' is read as another type than declared");
}

double ParameterReader::checkedNumber(const ConfigNode& value_node, const Parameter& p) const {
  const double value = value_node.asDouble();
  if (!p.inRange(value)) value_node.fail("value " + formatNumber(value) + " is out of range", p.expected());
  return value;
}

void ParameterReader::read(const std::string& key, double& value) const {
  const Parameter& p = declared(key, {ParameterType::kNumber});
  if (p.required || node_.has(key)) value = checkedNumber(node_[key], p);
}

void ParameterReader::read(const std::string& key, int& value) const {
  const Parameter& p = declared(key, {ParameterType::kInteger});
  if (!p.required && !node_.has(key)) return;
  // Integer bounds: an exclusive bound is the next integer inside.
  const double low =
      p.min ? (p.min->inclusive ? p.min->value : p.min->value + 1.0) : std::numeric_limits<int>::min();
  const double high =
      p.max ? (p.max->inclusive ? p.max->value : p.max->value - 1.0) : std::numeric_limits<int>::max();
  value = node_[key].asInt(static_cast<int>(low), static_cast<int>(high));
}

void ParameterReader::read(const std::string& key, std::uint32_t& value) const {
  int as_int = static_cast<int>(value);
  read(key, as_int);
  const Parameter& p = section_.at(key);
  if (!p.min || p.min->value < 0.0)
    throw std::logic_error("config key '" + key + "' is unsigned without a bound >= 0");
  value = static_cast<std::uint32_t>(as_int);
}

void ParameterReader::read(const std::string& key, bool& value) const {
  const Parameter& p = declared(key, {ParameterType::kBoolean});
  if (p.required || node_.has(key)) value = node_[key].asBool();
}

void ParameterReader::read(const std::string& key, std::string& value) const {
  const Parameter& p = declared(key, {ParameterType::kText, ParameterType::kChoice, ParameterType::kFile});
  if (!p.required && !node_.has(key)) return;
  const ConfigNode value_node = node_[key];
  std::string text = value_node.asString();
  if (p.type == ParameterType::kChoice) {
    bool known = false;
    for (const std::string& choice : p.choices) known = known || choice == text;
    if (!known) value_node.fail("value '" + text + "' is unknown", p.expected());
  } else if (p.type == ParameterType::kFile) {
    text = resolvePath(value_node.file(), text);  // against the file that set it (this one or a base)
    // The error_code overload: a name too long for the file system must not throw filesystem_error.
    std::error_code error;
    if (!std::filesystem::is_regular_file(text, error)) {
      value_node.fail("file '" + printable(text, 300) + "' does not exist", "a readable file");
    }
  }
  value = text;
}

void ParameterReader::read(const std::string& key, std::chrono::nanoseconds& value) const {
  const Parameter& p = declared(key, {ParameterType::kNumber});
  if (p.unit != "s")
    throw std::logic_error("config key '" + key + "' is read as a duration but its unit is not s");
  if (!p.required && !node_.has(key)) return;
  const double seconds = checkedNumber(node_[key], p);
  value = secondsToDuration(seconds);
}

void ParameterReader::read(const std::string& key, Eigen::Vector3d& value) const {
  std::array<double, 3> v{value.x(), value.y(), value.z()};
  read(key, v);
  value = Eigen::Vector3d(v[0], v[1], v[2]);
}

void ParameterReader::read(const std::string& key, std::array<double, 3>& value) const {
  const Parameter& p = declared(key, {ParameterType::kNumbers});
  if (p.count != 3) throw std::logic_error("config key '" + key + "' is not declared as 3 numbers");
  if (!p.required && !node_.has(key)) return;
  const std::vector<ConfigNode> elements = node_[key].elements(3, 3);
  for (std::size_t i = 0; i < 3; ++i) value[i] = checkedNumber(elements[i], p);
}

void ParameterReader::readDegrees(const std::string& key, double& radians) const {
  const Parameter& p = declared(key, {ParameterType::kNumber});
  if (p.unit.rfind("deg", 0) != 0)
    throw std::logic_error("config key '" + key + "' is read in degrees but its unit is not deg");
  if (p.required || node_.has(key)) radians = checkedNumber(node_[key], p) * kDegToRad;
}

double ParameterReader::number(const std::string& key) const {
  const Parameter& p = declared(key, {ParameterType::kNumber});
  return checkedNumber(node_[key], p);
}

int ParameterReader::integer(const std::string& key) const {
  int value = 0;
  (void)node_[key];  // required here, whatever the declaration says
  read(key, value);
  return value;
}

std::string ParameterReader::text(const std::string& key) const {
  std::string value;
  (void)node_[key];
  read(key, value);
  return value;
}

}  // namespace teleop::config
