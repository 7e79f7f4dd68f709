#pragma once
#include <chrono>
#include <cstdint>

#include "teleop/kinematics/chain_data.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/mapper/core_params.hpp"
#include "teleop/mapping/cartesian_mapper.hpp"

namespace teleop::mapper {

/// What the core did with a master sample.
enum class MasterOutcome {
  kCommand,       ///< publish `output` (engaged, or a disengaged hold)
  kNoCommand,     ///< accepted; nothing to publish (waiting to anchor)
  kRejectedJump,  ///< a joint moved faster than the master's velocity limits allow: ignored
};

/// The mapper station's decisions, free of DDS and configuration types (CSPM, eqs 4.1-4.3 with
/// the clutch). It owns the rules of when the slave may be commanded:
/// - It engages only while the operator's engage is in force: ENGAGE starts it; DISENGAGE or
///   ESTOP addressed to any station ends it; while e-stopped ENGAGE is refused until RESET.
/// - It anchors the indexing at the slave's EE only on a fresh slave joint state (one that arrived
///   within slave_state_max_age), so a dead slave's last pose is never an anchor.
/// - It re-anchors (never jumps the target) when the slave reports holding, after a master
///   timeout, when the master writer changes, and on a scale change.
/// - It rejects master samples whose joints moved faster than the master's velocity limits, judged
///   over the samples' arrival (monotonic) times, never over the master's own stamps (a master
///   with a skewed clock cannot widen it): each joint has a travel budget refilled at
///   velocity_max * master_jump_factor and holding at most one burst (master_jump_burst) plus
///   kJumpSlackRad. The next accepted sample after a rejected jump, a master timeout or a
///   writer change re-anchors.
/// Times are the caller's monotonic clock [ns] except sample times (wall clock of the master).
/// All per-sample calls are real-time safe.
class MapperCore {
 public:
  static constexpr double kJumpSlackRad = 1e-3;

  /// Throws std::invalid_argument for bad mapping params (set-up only).
  MapperCore(const kin::ChainModel& master, const kin::ChainModel& slave, const MapperCoreParams& params);

  // --- the operator's commands
  void engage();
  /// Disengage or e-stop, to any station: the operator's engage ends.
  void disengage();
  void estop();
  void reset();
  /// SET_SCALE: false (and nothing changes) when a scale is outside [kScaleMin, kScaleMax].
  bool setScale(double translation, double rotation);

  // --- the streams (already judged by their StreamGuard)
  /// A master joint sample that arrived at now_mono_ns; `new_writer` when the master stream
  /// changed writer. `time_s` is the sample's time for the twist (its source time on the
  /// mapper's time origin). Fills `output` for kCommand.
  MasterOutcome onMasterSample(const kin::JointVector& q_master, double time_s, std::int64_t now_mono_ns,
                               bool new_writer, mapping::MappingOutput& output);
  /// A slave joint sample that arrived at now_mono_ns.
  void onSlaveSample(const kin::JointVector& q_slave, std::int64_t now_mono_ns);
  /// The slave's own Status says it holds (waits for commands that start at its EE).
  void onSlaveHolding();
  /// Call every wake-up: detects the master timeout.
  void tick(std::int64_t now_mono_ns);

  bool engaged() const { return mapper_.engaged(); }
  bool estopped() const { return estopped_; }
  bool masterTimedOut() const { return master_timed_out_; }
  const mapping::MappingParams& mappingParams() const { return mapper_.params(); }
  const kin::Transform& lastTarget() const { return mapper_.lastTarget(); }
  std::uint64_t anchors() const { return anchors_; }
  std::uint64_t masterTimeouts() const { return master_timeouts_; }
  std::uint64_t rejectedJumps() const { return rejected_jumps_; }
  std::uint64_t refusedScales() const { return refused_scales_; }

 private:
  /// Where the slave side of a new anchor comes from.
  enum class SlaveAnchor {
    kSlavePose,   ///< the slave's measured EE: it holds and waits for commands that start there
    kLastTarget,  ///< the last commanded target: the slave is still following, continue seamlessly
  };
  bool slaveFresh(std::int64_t now_mono_ns) const;
  void tryAnchor(double time_s, std::int64_t now_mono_ns);
  void requestAnchor(SlaveAnchor source);

  const kin::ChainModel& master_model_;
  const kin::ChainModel& slave_model_;
  MapperCoreParams params_;
  mapping::CartesianMapper mapper_;
  kin::ChainData master_data_;
  kin::ChainData slave_data_;
  kin::JointVector velocity_max_;
  kin::JointVector q_master_last_;
  kin::JointVector jump_capacity_rad_;  ///< velocity_max * factor * burst + slack
  kin::JointVector jump_budget_rad_;    ///< travel each joint may still make now
  std::int64_t jump_budget_mono_ns_ = 0;
  bool have_master_ = false;
  std::int64_t master_arrival_last_mono_ns_ = 0;
  bool master_timed_out_ = false;
  bool jump_pending_ = false;  ///< samples were rejected since the last accepted one
  bool have_slave_ = false;
  std::int64_t slave_arrival_mono_ns_ = 0;
  bool engage_in_force_ = false;
  bool estopped_ = false;
  bool anchor_pending_ = false;
  SlaveAnchor anchor_source_ = SlaveAnchor::kSlavePose;
  std::uint64_t anchors_ = 0;
  std::uint64_t master_timeouts_ = 0;
  std::uint64_t rejected_jumps_ = 0;
  std::uint64_t refused_scales_ = 0;
};

}  // namespace teleop::mapper
