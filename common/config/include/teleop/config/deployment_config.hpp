#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "teleop/bilateral/contact_environment.hpp"
#include "teleop/bilateral/force_feedback_params.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/duration.hpp"
#include "teleop/driver/driver_thread.hpp"
#include "teleop/mapper/core_params.hpp"
#include "teleop/slave/controller_params.hpp"
#include "teleop/transport/impairment_params.hpp"
#include "teleop/transport/participant_defaults.hpp"

namespace teleop::config {

// Defaults are the struct initialisers below; keys, bounds, units and meanings are declared once
// in common/config/src/parameter_table.cpp (docs/parameters.md).

/// transport.security: 'open', or where the PKI's files are ({name}: the station's --name).
struct SecuritySettings {
  bool open = true;
  std::string protection;  ///< encrypt | sign
  /// pki_dir resolved against the deployment file; empty when the file gives none (then --pki-dir
  /// or $TELEOP_PKI_DIR must), and pki_dir_missing holds the error to raise in that case.
  std::string pki_dir;
  std::string pki_dir_missing;
  std::string identity_ca = "identity_ca.pem";
  std::string permissions_ca = "permissions_ca.pem";
  std::string governance = "governance.p7s";
  std::string certificate = "identities/{name}/cert.pem";
  std::string private_key = "identities/{name}/key.pem";
  std::string permissions = "identities/{name}/permissions.p7s";
  std::string identity_crl = "identity_crl.pem";  ///< the identity CA's revocation list (required)
  /// The identity CA may also be the permissions CA only when this says so (Fast DDS 2.9.1 lets
  /// a participant sign its own permissions when one CA does both).
  bool allow_shared_ca = false;
  std::string purpose = "production";   ///< production | development (read by make_pki.sh)
  std::vector<std::string> identities;  ///< station names that have credentials
  std::string identities_where;         ///< "file:line:col: key 'transport.security.identities': " for errors
};

/// transport section: how a process of this deployment joins DDS.
struct TransportSettings {
  int domain_id = 0;          ///< 0..232
  std::string profiles_file;  ///< resolved against the deployment file; exists
  std::string qos_file;       ///< resolved, exists; empty: the transport layer's default
  std::string participant_profile = transport::kDefaultParticipantProfile;
  std::string topic_prefix = transport::kDefaultTopicPrefix;
  transport::ImpairmentParams impairment;  ///< transport.impairment, read into the transport's own params
  /// "file:line:col: key 'transport.impairment': " (empty: the file has none), for the errors of
  /// ImpairmentParams::validate() (rules across keys), raised when a process reads the section.
  std::string impairment_where;
  SecuritySettings security;
  /// Who can reach an open deployment (security: open): "loopback" (default: this host only, the
  /// UDP transports bound to the loopback interface) or "network" (every interface: said so
  /// explicitly, for trusted isolated networks). Only with security: open.
  std::string open_scope = "loopback";
};

/// <station>.realtime: optional real-time settings of a station's process (docs/deployment.md,
/// "Real-time settings"). The defaults leave the process as the OS starts it.
struct RealtimeSettings {
  int priority = 0;          ///< 1..98: SCHED_FIFO at this priority; 0: normal scheduling
  std::vector<int> cpus;     ///< CPU indices the process may run on; empty: any
  bool lock_memory = false;  ///< mlockall: no page faults in the loop once it runs
};

/// master_station section.
struct MasterStationConfig {
  double rate_hz = 100.0;  ///< JointState publish rate (the seed's 10 ms step)
  /// sim | replay | plugin (driver_plugin): every one a driver plugin (docs/drivers.md), sim and
  /// replay the built-in ones.
  std::string driver = "sim";
  std::string replay_file;  ///< CSV t_ns,seq,q1..qN for the replay driver
  /// driver: plugin: a plugin name or path (relative to the deployment file) and its params.
  std::string driver_plugin;
  std::vector<std::pair<std::string, std::string>> driver_params;
  /// A driver measurement older than this at the read, or a driver call that takes longer, is a
  /// driver fault: the station publishes nothing more.
  std::chrono::nanoseconds driver_max_age{50'000'000};
  std::chrono::nanoseconds driver_max_call{50'000'000};
  std::string constraints_file;  ///< MasterIkParams file for the sim driver
  double status_rate_hz = 10.0;
  /// Operator commands stamped later than now + this are refused (all but ESTOP).
  std::chrono::nanoseconds max_clock_skew{50'000'000};
  RealtimeSettings realtime;
  /// The deployment's force_feedback section, set by the station's main (not keys of this section).
  bilateral::ForceFeedbackParams force_feedback;
};

/// mapper section: the core's params (their defaults are there, stated once) and the shell's
/// own keys.
struct MapperConfig : mapper::MapperCoreParams {
  std::string slave_name = "slave";  ///< the slave station whose Status triggers re-anchoring
  /// The deployment's force_feedback section, set by the mapper's main (not keys of this section).
  bilateral::ForceFeedbackParams force_feedback;
  double status_rate_hz = 10.0;
  std::chrono::nanoseconds max_sample_age{
      250'000'000};  ///< master/slave samples whose source is older are stale
  std::chrono::nanoseconds max_clock_skew{
      50'000'000};  ///< samples stamped later than now + this are future-dated
  /// Map a master sample on the DDS reception thread that delivered it (no hand-off to the loop
  /// thread: a thread wake-up less per sample); false: always on the loop thread. Off by
  /// default until two rare test failures around a killed mapper are explained
  /// (docs/benchmarks_latency.md); the latency benchmark turns it on.
  bool cycle_on_reception = false;
  RealtimeSettings realtime;
};

/// slave_station section: the controller's params (their defaults are there, stated once) and
/// the shell's own keys.
struct SlaveStationConfig : slave::ControllerParams {
  double max_cycle_rate_hz = 1000.0;  ///< ceiling of the control rate: faster commands are coalesced
  int max_cycle_burst = 3;            ///< cycles the ceiling lets run back to back (bunched commands)
  std::chrono::nanoseconds max_command_age{250'000'000};  ///< commands whose master sample is older are stale
  std::chrono::nanoseconds max_clock_skew{
      50'000'000};  ///< commands stamped later than now + this are future-dated
  /// Test use, simulated drivers only: the arm's start joints [rad] (empty: the robot file's
  /// initial_deg), and a joint (1..N; 0: none) that freezes sim_jam_after_s after the arm first moves.
  std::vector<double> sim_start_q;
  int sim_jam_joint = 0;
  double sim_jam_after_s = 0.0;
  /// Simulated drivers only: the walls of the arm's world (from a scenario's contact key, not a
  /// deployment key); the simulation reports their force on the EE as joint efforts.
  std::vector<bilateral::ContactPlane> sim_contact;
  /// Publish the EE contact wrench (teleop/slave/wrench) every cycle when
  /// force_feedback.enabled, with the slave's passivity controller: the deployment's
  /// force_feedback section, set by the station's main (not keys of this section).
  bilateral::ForceFeedbackParams force_feedback;
  /// sim (hydraulic-like lag) | kinematic (no lag, as the seed's simulation) | plugin (driver_plugin):
  /// every one a driver plugin (docs/drivers.md), sim and kinematic the built-in ones.
  std::string driver = "sim";
  /// driver: plugin: a plugin name (lib<name>.so on the driver search path) or a path (relative
  /// to the deployment file), and its params as text, in file order.
  std::string driver_plugin;
  std::vector<std::pair<std::string, std::string>> driver_params;
  /// A driver measurement older than this at the read, or a driver call that takes longer,
  /// faults the station (driver_fault; cleared by RESET once the driver activates again).
  std::chrono::nanoseconds driver_max_age{50'000'000};
  std::chrono::nanoseconds driver_max_call{50'000'000};
  double time_constant_s = 0.03;  ///< sim: first-order lag of each joint [s]
  double status_rate_hz = 10.0;
  /// Run a command's cycle (IK, driver) on the DDS reception thread that delivered it; false:
  /// always on the loop thread (also for a driver that must not run on a DDS thread). Off by
  /// default, as the mapper's.
  bool cycle_on_reception = false;
  /// The driver's calls on a thread of their own (slave_station.driver_thread); none: in the loop.
  std::optional<driver::DriverThreadSettings> driver_thread;
  RealtimeSettings realtime;
};

/// The ROS 2 mirror (teleop-ros2-mirror, docs/ros2.md): a read-only observer that republishes
/// the system in ROS 2 naming on a DDS domain of its own. A deployment opts in.
struct Ros2MirrorSettings {
  bool enabled = false;
  /// ASSUMPTION: ROS 2's default domain (ROS_DOMAIN_ID unset), where ROS 2 tools look first.
  int domain_id = 0;
  double rate_hz = 30.0;  ///< ASSUMPTION: rviz2 and plots need no more; the control path runs at 100 Hz+
  std::string ros_namespace = "teleop";  ///< topics rt/<namespace>/...; "" (written "/"): none
  /// ASSUMPTION (display only): where the master's base sits in the shared "world" frame, whose
  /// origin is the slave's base; its rotation is the mapping's index rotation.
  std::array<double, 3> master_base_offset_m = {0.0, -2.0, 0.0};
};

/// A ROS 2 namespace as written ("teleop", "/lab/teleop"; "/" the root) without its leading
/// '/', or nullopt when it is none: segments of letters, digits and '_', not starting with a
/// digit, joined by single '/'.
std::optional<std::string> rosNamespace(const std::string& text);
inline constexpr const char* kRosNamespaceExpected =
    "segments of letters, digits and _ (not starting with a digit) joined by /, e.g. teleop or /lab/teleop; "
    "/ for "
    "none";

/// A deployment file under config/deployments/: where every station finds its robots, its
/// DDS settings and its per-deployment tuning. Paths inside are relative to the file.
struct DeploymentConfig {
  std::string path;
  TransportSettings transport;
  std::string master_robot_file;
  std::string slave_robot_file;
  MasterStationConfig master;
  MapperConfig mapper;
  SlaveStationConfig slave;
  Ros2MirrorSettings ros2_mirror;
  bilateral::ForceFeedbackParams force_feedback;  ///< section force_feedback (absent: off)
};

/// Loads and validates a deployment file. Throws ConfigError.
DeploymentConfig loadDeployment(const std::string& path);
/// The same from a parsed file; its file() is the path that relative file names resolve against.
DeploymentConfig readDeployment(const ConfigNode& root);

}  // namespace teleop::config
