#include "teleop/ik/slave_ik_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace teleop::ik {
namespace {

void require(double value, const ParamRange& range, const char* field) {
  if (!range.contains(value))
    throw std::invalid_argument(std::string("SlaveIkParams.") + field + " = " + std::to_string(value) + ": expected " +
                                range.text());
}

}  // namespace

const char* toString(SlaveIkMethod method) {
  switch (method) {
    case SlaveIkMethod::kPseudoInverse: return "pinv";
    case SlaveIkMethod::kDampedLeastSquares: return "dls";
    case SlaveIkMethod::kJacobianTranspose: return "transpose";
    case SlaveIkMethod::kAdaptiveDamping: return "adaptive_dls";
  }
  return "unknown";
}

std::optional<SlaveIkMethod> slaveIkMethodFromString(std::string_view name) {
  for (SlaveIkMethod m : kSlaveIkMethods)
    if (name == toString(m)) return m;
  return std::nullopt;
}

void SlaveIkParams::validate() const {
  const int m = static_cast<int>(method);
  if (m < 0 || m > static_cast<int>(SlaveIkMethod::kAdaptiveDamping))
    throw std::invalid_argument("SlaveIkParams.method = " + std::to_string(m) +
                                ": expected one of pinv, dls, transpose, adaptive_dls");
  require(orientation_weight, kOrientationWeightRange, "orientation_weight");
  require(tolerance, kToleranceRange, "tolerance");
  require(max_iterations, kMaxIterationsRange, "max_iterations");
  require(max_step_rad, kMaxStepRadRange, "max_step_rad");
  require(condition_number_cutoff, kConditionNumberCutoffRange, "condition_number_cutoff");
  require(max_halvings, kMaxHalvingsRange, "max_halvings");
  require(damping, kDampingRange, "damping");
  require(transpose_gain, kTransposeGainRange, "transpose_gain");
  require(singular_threshold, kSingularThresholdRange, "singular_threshold");
  require(max_damping, kMaxDampingRange, "max_damping");
}

}  // namespace teleop::ik
