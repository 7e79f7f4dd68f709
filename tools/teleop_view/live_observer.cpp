#include "live_observer.hpp"

#include "teleop/console/operator_console.hpp"
#include "teleop/transport/topics.hpp"

namespace teleop::view {
namespace {

// Latest value only: the viewer draws the newest sample at each display frame; older ones are
// overwritten in the mailbox, never queued. Status keeps a slot per station (three, and room).
template <class T>
transport::TopicSpec<T> latestOnly(transport::TopicSpec<T> spec, std::size_t depth) {
  spec.mailbox_depth = depth;
  return spec;
}

JointSample jointSample(const msg::JointState& m, bool slave) {
  JointSample s;
  s.t_ns = slave ? m.publish_time_ns() : m.source_time_ns();  // as the recorder's t_ns
  s.source_t_ns = m.source_time_ns();
  s.seq = m.sequence_number();
  s.q = m.position();
  return s;
}

constexpr std::size_t kMaxStations = 16;

ForceSample forceSample(const msg::Wrench& m) {
  return {m.publish_time_ns(), {m.force().x(), m.force().y(), m.force().z()}};
}

}  // namespace

void SeqGapCounter::note(std::uint64_t seq) {
  const std::uint64_t last = last_seq.load(std::memory_order_relaxed);
  if (seen.load(std::memory_order_relaxed) && seq > last + 1) {
    lost.fetch_add(seq - last - 1, std::memory_order_relaxed);
  }
  last_seq.store(seq, std::memory_order_relaxed);
  seen.store(true, std::memory_order_relaxed);
}

void LiveObserver::onJoint(void* counter, const msg::JointState& sample, const transport::SampleOrigin&) {
  static_cast<SeqGapCounter*>(counter)->note(sample.sequence_number());
}

void LiveObserver::onCommand(void* counter, const msg::CartesianCommand& sample,
                             const transport::SampleOrigin&) {
  static_cast<SeqGapCounter*>(counter)->note(sample.sequence_number());
}

LiveObserver::LiveObserver(transport::Participant& participant, bool force_feedback)
    : master_sub_(participant, latestOnly(transport::topics::kMasterJointState, 1), &LiveObserver::onJoint,
                  &master_gaps_),
      slave_sub_(participant, latestOnly(transport::topics::kSlaveJointState, 1), &LiveObserver::onJoint,
                 &slave_gaps_),
      command_sub_(participant, latestOnly(transport::topics::kSlaveCartesianCommand, 1),
                   &LiveObserver::onCommand, &command_gaps_),
      status_sub_(participant, latestOnly(transport::topics::kStatus, 32)) {
  if (!force_feedback) return;
  wrench_sub_ = std::make_unique<transport::Subscriber<msg::Wrench>>(
      participant, latestOnly(transport::topics::kSlaveWrench, 1));
  force_sub_ = std::make_unique<transport::Subscriber<msg::Wrench>>(
      participant, latestOnly(transport::topics::kMasterForce, 1));
}

LiveObserver::Arrivals LiveObserver::snapshot(ViewFrame& frame) {
  Arrivals arrivals;
  if (master_sub_.take(joint_msg_)) {
    frame.master = jointSample(joint_msg_, false);
    arrivals.master = true;
  }
  if (slave_sub_.take(joint_msg_)) {
    frame.slave = jointSample(joint_msg_, true);
    if (joint_msg_.source_time_ns() != 0)
      frame.e2e_ns = joint_msg_.publish_time_ns() - joint_msg_.source_time_ns();
    arrivals.slave = true;
  }
  if (command_sub_.take(command_msg_)) {
    const auto& p = command_msg_.base_T_target().position();
    frame.command = CommandSample{command_msg_.publish_time_ns(),
                                  command_msg_.sequence_number(),
                                  {p.x(), p.y(), p.z()},
                                  command_msg_.engaged()};
    arrivals.command = true;
  }
  if (wrench_sub_ && wrench_sub_->take(wrench_msg_)) frame.slave_wrench = forceSample(wrench_msg_);
  if (force_sub_ && force_sub_->take(wrench_msg_)) frame.master_force = forceSample(wrench_msg_);
  while (status_sub_.take(status_msg_)) {
    StationSample s;
    const msg::StationStatus& m = status_msg_;
    s.t_ns = m.publish_time_ns();
    s.state = console::toString(m.state());
    s.solver_status = console::toString(m.solver_status());
    s.residual = m.residual();
    s.min_singular_value = m.min_singular_value();
    s.tracking_error_m = m.tracking_error_m();
    s.hop_latency_last_ns = m.hop_latency_last_ns();
    s.source_latency_last_ns = m.source_latency_last_ns();
    s.received = m.received_count();
    s.rejected = m.rejected_count();
    s.stale = m.stale_count();
    s.dropped = m.dropped_count();
    s.unsafe = m.unsafe_count();
    s.hold_reason = m.hold_reason().to_string();
    s.message = m.message().to_string();
    s.secured = m.secured();
    std::string name = m.station_name().to_string();
    // A foreign writer inventing names must not grow the panel without bound.
    if (frame.stations.count(name) || frame.stations.size() < kMaxStations) {
      frame.stations[name] = s;
      arrivals.statuses.push_back(std::move(name));
    }
  }
  frame.mode = "live";
  const LostCounts now{master_gaps_.lost.load(), slave_gaps_.lost.load(), command_gaps_.lost.load()};
  frame.lost.master += now.master - reported_.master;
  frame.lost.slave += now.slave - reported_.slave;
  frame.lost.command += now.command - reported_.command;
  reported_ = now;
  return arrivals;
}

}  // namespace teleop::view
