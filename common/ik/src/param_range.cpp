#include "teleop/ik/param_range.hpp"

#include <sstream>
#include <stdexcept>

namespace teleop::ik {

std::string ParamRange::text() const {
  std::ostringstream out;
  out << "in " << (min.inclusive ? '[' : '(') << min.value << ", " << max.value << (max.inclusive ? ']' : ')');
  return out.str();
}

void throwInvalidParam(std::string_view key, double value, std::string_view expected) {
  std::ostringstream out;
  out << key << " = " << value << ": expected " << expected;
  throw std::invalid_argument(out.str());
}

void requireInRange(double value, const ParamRange& range, std::string_view key) {
  if (!range.contains(value)) throwInvalidParam(key, value, range.text());
}

}  // namespace teleop::ik
