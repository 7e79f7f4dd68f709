#include "teleop/ik/slave_ik_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace teleop::ik {
namespace {

void require(bool ok, const char* field, const std::string& expected, double value) {
  if (!ok)
    throw std::invalid_argument(std::string("SlaveIkParams.") + field + " = " + std::to_string(value) +
                                ": expected " + expected);
}

bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }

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
  for (SlaveIkMethod m : {SlaveIkMethod::kPseudoInverse, SlaveIkMethod::kDampedLeastSquares,
                          SlaveIkMethod::kJacobianTranspose, SlaveIkMethod::kAdaptiveDamping})
    if (name == toString(m)) return m;
  return std::nullopt;
}

void SlaveIkParams::validate() const {
  const int m = static_cast<int>(method);
  require(m >= 0 && m <= static_cast<int>(SlaveIkMethod::kAdaptiveDamping), "method",
          "one of pinv, dls, transpose, adaptive_dls", m);
  require(finitePositive(orientation_weight), "orientation_weight", "finite and > 0 [m/rad]",
          orientation_weight);
  require(finitePositive(tolerance), "tolerance", "finite and > 0 [m]", tolerance);
  require(max_iterations >= 1, "max_iterations", ">= 1", max_iterations);
  require(finitePositive(max_step_rad), "max_step_rad", "finite and > 0 [rad]", max_step_rad);
  require(std::isfinite(condition_number_cutoff) && condition_number_cutoff > 1.0,
          "condition_number_cutoff", "finite and > 1", condition_number_cutoff);
  require(max_halvings >= 0 && max_halvings <= 60, "max_halvings", "in [0, 60]", max_halvings);
  require(finitePositive(damping), "damping", "finite and > 0 [m]", damping);
  require(finitePositive(transpose_gain) && transpose_gain <= 1.0, "transpose_gain", "in (0, 1]",
          transpose_gain);
  require(finitePositive(singular_threshold), "singular_threshold", "finite and > 0 [m]",
          singular_threshold);
  require(finitePositive(max_damping), "max_damping", "finite and > 0 [m]", max_damping);
}

}  // namespace teleop::ik
