#include "teleop/ik/param_range.hpp"

#include <sstream>

namespace teleop::ik {

std::string ParamRange::text() const {
  std::ostringstream out;
  out << "in " << (min.inclusive ? '[' : '(') << min.value << ", " << max.value << (max.inclusive ? ']' : ')');
  return out.str();
}

}  // namespace teleop::ik
