#include "teleop/ik/slave_ik_params.hpp"

#include "teleop/ik/enum_words.hpp"


namespace teleop::ik {

const char* toString(SlaveIkMethod method) {
  switch (method) {
    case SlaveIkMethod::kPseudoInverse: return "pinv";
    case SlaveIkMethod::kDampedLeastSquares: return "dls";
    case SlaveIkMethod::kJacobianTranspose: return "transpose";
    case SlaveIkMethod::kAdaptiveDamping: return "adaptive_dls";
  }
  return "unknown";
}

std::optional<SlaveIkMethod> slaveIkMethodFromString(std::string_view name) { return fromWord(name, kSlaveIkMethods); }

void SlaveIkParams::validate() const {
  requireOneOf(method, kSlaveIkMethods, "method");
  requireInRanges(*this, kSlaveIkFields);
}

}  // namespace teleop::ik
