#include "teleop/config/parameter.hpp"

#include <climits>
#include <cmath>
#include <stdexcept>

#include "number_text.hpp"

namespace teleop::config {
namespace {

std::string orList(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
    out += words[i];
  }
  return out;
}

}  // namespace

bool Parameter::inRange(double value) const {
  if (!std::isfinite(value)) return false;
  if (min && (min->inclusive ? value < min->value : value <= min->value)) return false;
  if (max && (max->inclusive ? value > max->value : value >= max->value)) return false;
  return true;
}

std::string Parameter::expected() const {
  auto range = [this]() -> std::string {
    if (!min && !max) return "";
    std::string text = " in ";
    text += min ? (min->inclusive ? "[" : "(") + formatNumber(min->value) : std::string("(-inf");
    text += ", ";
    text += max ? formatNumber(max->value) + (max->inclusive ? "]" : ")") : std::string("inf)");
    return text;
  };
  switch (type) {
    case ParameterType::kNumber:
      return "a number" + range();
    case ParameterType::kInteger: {
      // As inclusive integers, the way ConfigNode::asInt states its range.
      const long long low =
          min ? static_cast<long long>(min->inclusive ? min->value : min->value + 1) : INT_MIN;
      const long long high =
          max ? static_cast<long long>(max->inclusive ? max->value : max->value - 1) : INT_MAX;
      return "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
    }
    case ParameterType::kBoolean:
      return "true or false";
    case ParameterType::kText:
      return "a non-empty string";
    case ParameterType::kChoice:
      return orList(choices);
    case ParameterType::kAngle:
      return "radians as a number or an expression like -pi/2";
    case ParameterType::kNumbers: {
      // count 0: one per joint of the robot, whatever its joint count.
      const std::string how_many = count == 0 ? "one number per joint" : std::to_string(count) + " numbers";
      return how_many + (range().empty() ? "" : ", each" + range());
    }
    case ParameterType::kFile:
      return "a file, relative to this one";
    case ParameterType::kSection:
      return "a map";
    case ParameterType::kList:
      return "a list of maps";
    case ParameterType::kAny:
      return "see the description";
  }
  return "";
}

const Parameter& ParameterSection::at(const std::string& key) const {
  for (const Parameter& p : parameters) {
    if (p.key == key) return p;
  }
  throw std::logic_error("config section '" + file + ": " + path + "' declares no key '" + key + "'");
}

std::string ParameterSection::keyList() const {
  std::string out;
  for (const Parameter& p : parameters) out += out.empty() ? p.key : ", " + p.key;
  return out;
}

}  // namespace teleop::config
