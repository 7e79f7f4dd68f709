#pragma once

namespace teleop::transport {

/// The defaults of where a participant joins, declared once: transport::TransportConfig and the
/// deployment file's `transport` section (config::TransportSettings, the parameter table and
/// docs/parameters.md) start from these.
/// The <participant> profile of config/dds/profiles.xml a participant is created from.
inline constexpr const char* kDefaultParticipantProfile = "teleop_participant";
/// First part of every topic name ("teleop/master/joint_state").
inline constexpr const char* kDefaultTopicPrefix = "teleop";
/// The largest DDS domain id the default RTPS port mapping allows (0..232): the bound of every
/// domain id a file or a command line gives.
inline constexpr int kMaxDomainId = 232;

}  // namespace teleop::transport
