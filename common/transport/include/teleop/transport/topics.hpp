#pragma once
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/msg/Wrench.h"
#include "teleop/transport/topic_spec.hpp"

namespace teleop::transport::topics {

// The system's topics (docs/transport.md). The two control streams keep a short FIFO for the
// application: samples that arrive together (a consumer woken late, a sender catching up after an
// overrun) are each processed, in order and microseconds apart, instead of the older being
// overwritten; a stall longer than the FIFO drops the oldest, so freshness stays bounded. Every
// single-writer stream keeps at least two: the mailbox is fair between writers (a full one drops
// the arriving writer's own oldest sample), so a second writer, however fast, never hides the
// pinned writer's newest sample from its StreamGuard (with one slot it could, and the pinned
// writer would look silent and be replaced). Commands and status keep a few, so a burst or
// several stations' reports are not lost between two cycles.

/// Master arm joints, master_station -> mapper, recorder.
inline constexpr TopicSpec<msg::JointState> kMasterJointState{
    "master/joint_state", "teleop_stream_writer", "teleop_stream_reader", 4};
/// Target EE pose and twist in the slave base frame, mapper -> slave_station.
inline constexpr TopicSpec<msg::CartesianCommand> kSlaveCartesianCommand{
    "slave/cartesian_command", "teleop_stream_writer", "teleop_stream_reader", 4};
/// Slave arm joints, slave_station -> mapper, recorder.
inline constexpr TopicSpec<msg::JointState> kSlaveJointState{
    "slave/joint_state", "teleop_stream_writer", "teleop_stream_reader", 4};
/// The slave's contact wrench at the EE, slave base frame, slave_station -> mapper, recorder
/// (bilateral teleoperation; written only with force_feedback enabled).
inline constexpr TopicSpec<msg::Wrench> kSlaveWrench{"slave/wrench", "teleop_stream_writer", "teleop_stream_reader", 4};
/// The force for the operator, master base frame, mapper -> master_station, recorder.
inline constexpr TopicSpec<msg::Wrench> kMasterForce{"master/force", "teleop_stream_writer", "teleop_stream_reader", 4};
/// Engage / disengage / e-stop / reset / scale, teleopctl -> stations. The reader keeps 256 in
/// its own history without data-sharing (a data-sharing reader reads from the writer's history,
/// which a storm of commands overwrites), and the stations' mailboxes hold 64; drops are counted.
/// An e-stop never depends on these depths: it is latched on arrival (EstopLatch).
inline constexpr TopicSpec<msg::OperatorCommand> kOperatorCommand{
    "operator/command", "teleop_command_writer", "teleop_command_reader", 64, 256};
/// One instance per station name, stations -> teleopctl, recorder, viewer.
inline constexpr TopicSpec<msg::StationStatus> kStatus{
    "status", "teleop_status_writer", "teleop_status_reader", 16};

}  // namespace teleop::transport::topics
