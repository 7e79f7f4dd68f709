#include "teleop/bilateral/force_gate.hpp"

#include <stdexcept>

namespace teleop::bilateral {

const char* toString(ForceGateState state) {
  switch (state) {
    case ForceGateState::kPassing: return "passing";
    case ForceGateState::kNoSample: return "no_sample";
    case ForceGateState::kDisengaged: return "disengaged";
    case ForceGateState::kEstopped: return "estopped";
    case ForceGateState::kStale: return "stale";
    case ForceGateState::kFuture: return "future";
  }
  return "unknown";
}

ForceGate::ForceGate(const ForceGateParams& params) : params_(params) {
  if (params.max_age.count() <= 0 || params.max_skew.count() <= 0)
    throw std::invalid_argument("force gate: max_age and max_skew > 0 expected");
}

ForceGateState ForceGate::check(std::int64_t now_ns, std::int64_t sample_time_ns, bool engaged, bool estopped) const {
  if (estopped) return ForceGateState::kEstopped;
  if (!engaged) return ForceGateState::kDisengaged;
  if (sample_time_ns < 0) return ForceGateState::kNoSample;
  if (sample_time_ns > now_ns + params_.max_skew.count()) return ForceGateState::kFuture;
  if (now_ns - sample_time_ns > params_.max_age.count()) return ForceGateState::kStale;
  return ForceGateState::kPassing;
}

Eigen::Vector3d gatedForce(ForceLimiter& limiter, ForceGateState state, const Eigen::Vector3d& desired, double dt) {
  if (state != ForceGateState::kPassing) {
    limiter.zero();
    return Eigen::Vector3d::Zero();
  }
  return limiter.limit(desired, dt);
}

}  // namespace teleop::bilateral
