#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/msg/Wrench.h"
#include "teleop/transport/participant.hpp"
#include "teleop/transport/subscriber.hpp"
#include "view_frame.hpp"

namespace teleop::view {

/// Sequence gaps of one stream, counted on the DDS reception thread with atomics only (the
/// arrival hook must not block). A sequence number that goes back is a restarted writer: the
/// count goes on from its first sample.
struct SeqGapCounter {
  std::atomic<std::uint64_t> last_seq{0};
  std::atomic<std::uint64_t> lost{0};
  std::atomic<bool> seen{false};
  void note(std::uint64_t seq);
};

/// The read-only DDS side of the viewer: subscribes to the master and slave joint states, the
/// Cartesian commands, force feedback's two force streams and every station's Status, like teleop-launch's recorder, but keeps only
/// the latest of each. The Fast DDS listener threads only swap a sample into a latest-value
/// mailbox (depth 1; Status: a few slots, one per station) and bump atomic counters; they never
/// wait for the display or the network. snapshot() runs on the viewer's display thread.
class LiveObserver {
 public:
  /// Creates the readers on `participant` (the viewer identity); with `force_feedback` (the
  /// deployment's force_feedback.enabled) also of the slave's wrench and the master's force.
  /// Throws TransportError.
  LiveObserver(transport::Participant& participant, bool force_feedback);

  /// What a snapshot() took: which streams had a new sample (the viewer's SilenceWatch).
  struct Arrivals {
    bool master = false, slave = false, command = false;
    std::vector<std::string> statuses;  ///< station names whose Status arrived
  };

  /// Takes what arrived since the last call into `frame`: a stream with nothing new keeps the
  /// frame's value (so a frame outlives a rejoin, a new observer), lost counts are added to.
  Arrivals snapshot(ViewFrame& frame);

 private:
  static void onJoint(void* counter, const msg::JointState& sample, const transport::SampleOrigin& origin);
  static void onCommand(void* counter, const msg::CartesianCommand& sample, const transport::SampleOrigin& origin);

  SeqGapCounter master_gaps_, slave_gaps_, command_gaps_;
  transport::Subscriber<msg::JointState> master_sub_;
  transport::Subscriber<msg::JointState> slave_sub_;
  transport::Subscriber<msg::CartesianCommand> command_sub_;
  transport::Subscriber<msg::StationStatus> status_sub_;
  std::unique_ptr<transport::Subscriber<msg::Wrench>> wrench_sub_, force_sub_;  ///< force feedback on only
  msg::JointState joint_msg_;
  msg::CartesianCommand command_msg_;
  msg::StationStatus status_msg_;
  msg::Wrench wrench_msg_;
  LostCounts reported_;  ///< lost counts already added to a frame
};

}  // namespace teleop::view
