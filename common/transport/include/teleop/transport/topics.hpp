#pragma once
#include "teleop/msg/CartesianCommand.h"
#include "teleop/msg/JointState.h"
#include "teleop/msg/OperatorCommand.h"
#include "teleop/msg/StationStatus.h"
#include "teleop/transport/topic_spec.hpp"

namespace teleop::transport::topics {

// The system's topics (docs/transport.md). Streams keep only the latest sample for the
// application: an older one is useless once a newer one has arrived. Commands and status keep
// a few, so a burst or several stations' reports are not lost between two loop cycles.

/// Master arm joints, master_station -> mapper, recorder.
inline constexpr TopicSpec<msg::JointState> kMasterJointState{
    "master/joint_state", "teleop_stream_writer", "teleop_stream_reader", 1};
/// Target EE pose and twist in the slave base frame, mapper -> slave_station.
inline constexpr TopicSpec<msg::CartesianCommand> kSlaveCartesianCommand{
    "slave/cartesian_command", "teleop_stream_writer", "teleop_stream_reader", 1};
/// Slave arm joints, slave_station -> mapper, recorder.
inline constexpr TopicSpec<msg::JointState> kSlaveJointState{
    "slave/joint_state", "teleop_stream_writer", "teleop_stream_reader", 1};
/// Engage / disengage / e-stop / reset / scale, teleopctl -> stations.
inline constexpr TopicSpec<msg::OperatorCommand> kOperatorCommand{
    "operator/command", "teleop_command_writer", "teleop_command_reader", 16};
/// One instance per station name, stations -> teleopctl, recorder, viewer.
inline constexpr TopicSpec<msg::StationStatus> kStatus{
    "status", "teleop_status_writer", "teleop_status_reader", 16};

}  // namespace teleop::transport::topics
