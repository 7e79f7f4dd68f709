#include "teleop/ik/slave_ik_params.hpp"

#include "teleop/ik/enum_words.hpp"


namespace teleop::ik {

std::optional<SlaveIkMethod> slaveIkMethodFromString(std::string_view name) { return words::valueOf(name, kSlaveIkMethodWords); }

void SlaveIkParams::validate() const {
  requireOneOf(method, kSlaveIkMethodWords, "method");
  requireInRanges(*this, kSlaveIkFields);
}

}  // namespace teleop::ik
