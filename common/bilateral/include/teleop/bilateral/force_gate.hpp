#pragma once
#include <Eigen/Core>
#include <chrono>
#include <cstdint>

#include "teleop/bilateral/force_limiter.hpp"

namespace teleop::bilateral {

/// When the reflected force may reach the operator (docs/bilateral.md, "Safety").
struct ForceGateParams {
  /// A force sample whose source is older than this is stale. ASSUMPTION: 50 ms, five 10 ms
  /// cycles; a force that old pushes the hand against a wall the slave has already left.
  std::chrono::nanoseconds max_age{50'000'000};
  /// A sample stamped later than now + this is future-dated (a clock stepped, or a forged stamp).
  std::chrono::nanoseconds max_skew{50'000'000};
};

/// Why the force is or is not passed this cycle.
enum class ForceGateState {
  kPassing,     ///< engaged, not e-stopped, the newest sample fresh
  kNoSample,    ///< no force sample received yet
  kDisengaged,  ///< the clutch is open
  kEstopped,    ///< an e-stop holds
  kStale,       ///< the newest sample is older than max_age (the stream is lost or late)
  kFuture,      ///< the newest sample is stamped beyond now + max_skew
};
const char* toString(ForceGateState state);

/// The gate: one check per cycle from the station's state and the newest sample's source time.
/// E-stop wins over everything. Real-time safe.
class ForceGate {
 public:
  /// Throws std::invalid_argument unless both times are > 0. Set-up only.
  explicit ForceGate(const ForceGateParams& params);
  /// `sample_time_ns` < 0: no sample yet.
  ForceGateState check(std::int64_t now_ns, std::int64_t sample_time_ns, bool engaged, bool estopped) const;

 private:
  ForceGateParams params_;
};

/// The force for the operator this cycle: the desired one through the limiter while the gate
/// passes; zero at once otherwise (the limiter reset, so the force rises again from zero at its
/// rate bound when the gate opens).
Eigen::Vector3d gatedForce(ForceLimiter& limiter, ForceGateState state, const Eigen::Vector3d& desired, double dt);

}  // namespace teleop::bilateral
