// The one declaration of every key of the deployment, scenario, robot and constraints files:
// type, default, unit, bounds, meaning. Defaults are taken from the structs the keys fill (so a
// struct's initialiser is the default, stated once); bounds live here, except those of the IK
// params, which their structs declare (k...Range in common/ik, also checked by validate()) and
// this table publishes. To change what a file may hold, edit that one declaration; docs/parameters.md is
// generated from it (teleop-params --markdown).
#include "teleop/config/parameter_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "number_text.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/driver/driver_thread.hpp"
#include "teleop/ik/master_ik_params.hpp"
#include "teleop/ik/slave_ik_params.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/mapping/mapping_params.hpp"

namespace teleop::config {
namespace {

using T = ParameterType;
constexpr double kRadToDeg = 180.0 / M_PI;
// A workspace corner beyond this [m] from the slave base is no cell's (the Titan reaches 2 m).
constexpr double kMaxWorkspaceM = 5.0;

Bound atLeast(double v) { return {v, true}; }
Bound atMost(double v) { return {v, true}; }

double seconds(std::chrono::nanoseconds d) { return toSeconds(d); }

Bound lowerOf(const ik::ParamRange& r) { return {r.min.value, r.min.inclusive}; }
Bound upperOf(const ik::ParamRange& r) { return {r.max.value, r.max.inclusive}; }

Parameter number(std::string key, double fallback, std::string unit, Bound min, Bound max,
                 std::string description) {
  Parameter p;
  p.key = std::move(key);
  p.type = T::kNumber;
  p.default_text = formatNumber(fallback);
  p.unit = std::move(unit);
  p.min = min;
  p.max = max;
  p.description = std::move(description);
  return p;
}

Parameter requiredNumber(std::string key, std::string unit, Bound min, Bound max, std::string description) {
  Parameter p = number(std::move(key), 0.0, std::move(unit), min, max, std::move(description));
  p.required = true;
  p.default_text.clear();
  return p;
}

Parameter integer(std::string key, int fallback, Bound min, Bound max, std::string description) {
  Parameter p = number(std::move(key), fallback, "", min, max, std::move(description));
  p.type = T::kInteger;
  return p;
}

// A key whose bounds are declared with its field in the IK params (validate() checks the same).
Parameter number(std::string key, double fallback, std::string unit, const ik::ParamRange& range,
                 std::string description) {
  return number(std::move(key), fallback, std::move(unit), lowerOf(range), upperOf(range),
                std::move(description));
}

Parameter integer(std::string key, int fallback, const ik::ParamRange& range, std::string description) {
  return integer(std::move(key), fallback, lowerOf(range), upperOf(range), std::move(description));
}

Parameter boolean(std::string key, bool fallback, std::string description) {
  Parameter p;
  p.key = std::move(key);
  p.type = T::kBoolean;
  p.default_text = fallback ? "true" : "false";
  p.description = std::move(description);
  return p;
}

Parameter text(std::string key, std::string fallback, std::string description) {
  Parameter p;
  p.key = std::move(key);
  p.type = T::kText;
  p.required = fallback.empty();
  p.default_text = std::move(fallback);
  p.description = std::move(description);
  return p;
}

Parameter choice(std::string key, std::string fallback, std::vector<std::string> choices,
                 std::string description) {
  Parameter p = text(std::move(key), std::move(fallback), std::move(description));
  p.type = T::kChoice;
  p.choices = std::move(choices);
  return p;
}

Parameter file(std::string key, bool required, std::string description) {
  Parameter p = text(std::move(key), "", std::move(description));
  p.type = T::kFile;
  p.required = required;
  return p;
}

Parameter numbers(std::string key, std::size_t count, std::string fallback, std::string unit,
                  std::optional<Bound> min, std::optional<Bound> max, std::string description) {
  Parameter p;
  p.key = std::move(key);
  p.type = T::kNumbers;
  p.count = count;
  p.required = fallback.empty();
  p.default_text = std::move(fallback);
  p.unit = std::move(unit);
  p.min = min;
  p.max = max;
  p.description = std::move(description);
  return p;
}

Parameter structured(std::string key, ParameterType type, bool required, std::string description) {
  Parameter p;
  p.key = std::move(key);
  p.type = type;
  p.required = required;
  p.description = std::move(description);
  return p;
}

// driver: plugin's four keys, the same in both stations' sections (docs/drivers.md).
std::vector<Parameter> driverPluginKeys(std::chrono::nanoseconds max_age, std::chrono::nanoseconds max_call) {
  return {text("driver_plugin", "",
               "driver: plugin: a plugin name (lib<name>.so on the driver search path) or the plugin's path, "
               "relative to this file (required with driver: plugin)"),
          structured("driver_params", T::kAny, false,
                     "driver: plugin: a map of the plugin's own params (scalars), given to it as text"),
          number("driver_max_age_s", seconds(max_age), "s", atLeast(1e-3), atMost(1),
                 "a driver measurement older than this when read is a driver fault"),
          number("driver_max_call_s", seconds(max_call), "s", atLeast(1e-3), atMost(1),
                 "a driver read or write that takes longer is a driver fault")};
}

Parameter section(std::string key, bool required, std::string description) {
  return structured(std::move(key), T::kSection, required, std::move(description));
}

std::string vector3Text(double x, double y, double z) {
  return "[" + formatNumber(x) + ", " + formatNumber(y) + ", " + formatNumber(z) + "]";
}

// ---- deployment file -----------------------------------------------------------------------

std::vector<Parameter> slaveIkKeys() {
  using S = ik::SlaveIkParams;
  const S d;
  return {
      choice("method", ik::toString(d.method), {"pinv", "dls", "transpose", "adaptive_dls"},
             "update rule: pseudo-inverse (4.2.1), damped least squares (eq 4.11), Jacobian transpose (eq "
             "4.18), "
             "adaptive damping"),
      number("orientation_weight", d.orientation_weight, "m/rad", S::kOrientationWeightRange,
             "w: 1 rad of orientation error weighs as much as w metres of position error"),
      number("tolerance", d.tolerance, "m", S::kToleranceRange,
             "converged when the weighted error is below this"),
      integer("max_iterations", d.max_iterations, S::kMaxIterationsRange, "iterations per solve (per cycle)"),
      number("max_step_rad", d.max_step_rad, "rad", S::kMaxStepRadRange,
             "largest change of any joint in one iteration; a larger step is scaled down as a whole"),
      number("condition_number_cutoff", d.condition_number_cutoff, "", S::kConditionNumberCutoffRange,
             "pinv: singular values below sigma_max / this are dropped (the seed's 25)"),
      integer("max_halvings", d.max_halvings, S::kMaxHalvingsRange, "pinv: halvings of dx per iteration"),
      number("damping", d.damping, "m", S::kDampingRange, "dls: lambda of eq 4.11 (the seed's 3.5)"),
      number("transpose_gain", d.transpose_gain, "", S::kTransposeGainRange,
             "transpose: multiplier on Buss's step length"),
      number("singular_threshold", d.singular_threshold, "m", S::kSingularThresholdRange,
             "adaptive_dls: damping switches on below this smallest singular value"),
      number("max_damping", d.max_damping, "m", S::kMaxDampingRange, "adaptive_dls: largest lambda"),
  };
}

const char* const kRealtimeDescription =
    "optional real-time settings of the station's process, applied before it joins DDS (its DDS threads "
    "inherit "
    "them); each one it may not use is a warning and the station runs without it (docs/deployment.md)";

std::vector<Parameter> realtimeKeys() {
  const RealtimeSettings d;
  return {
      integer(
          "priority", d.priority, atLeast(0), atMost(98),
          "SCHED_FIFO priority of the process's threads; 0: normal scheduling. The kernel's RT throttling "
          "(sched_rt_runtime_us) keeps a share of every core for the rest of the host"),
      structured("cpus", T::kAny, false, "CPU indices (0..1023) the process may run on; absent or []: any"),
      boolean("lock_memory", d.lock_memory, "mlockall: every page of the process stays in memory")};
}

std::vector<Parameter> driverThreadKeys() {
  const driver::DriverThreadSettings d;
  return {
      number("rate_hz", d.rate_hz, "Hz", atLeast(10), atMost(20000),
             "the driver thread's rate: a read and a write of the newest set-point per period"),
      integer(
          "priority", d.priority, atLeast(0), atMost(98),
          "SCHED_FIFO priority of the driver thread; 0: the process's scheduling (normal unless its realtime "
          "section sets a priority); a warning if not allowed"),
      structured("cpus", T::kAny, false,
                 "CPU indices (0..1023) the driver thread may run on; absent or []: the process's CPUs"),
      number("setpoint_max_age_s", seconds(d.setpoint_max_age), "s", atLeast(1e-3), atMost(1),
             "a set-point the station wrote longer ago is not written again (a stopped station loop "
             "leaves the arm to its own command timeout); at least two station cycles (2 / rate_hz)")};
}

std::vector<ParameterSection> deploymentSections() {
  const MasterStationConfig master;
  const MapperConfig mapper;
  const SlaveStationConfig slave;
  const TransportSettings transport;
  const ImpairmentSettings impairment;
  const SecuritySettings security;
  const mapping::MappingParams mapping;
  const Ros2MirrorSettings mirror;
  const std::string f = "deployment";
  std::vector<ParameterSection> sections = {
      {f,
       "",
       "a deployment: where every station finds its robots, its DDS settings and its tuning "
       "(config/deployments/)",
       {text("description", "-", "what the deployment is for"),
        section("transport", true, "DDS domain, profiles, topic prefix, impairment, security"),
        section("robots", true, "the robot files"), section("master_station", true, "teleop-master"),
        section("mapper", true, "teleop-mapper"), section("slave_station", true, "teleop-slave"),
        section("ros2_mirror", false,
                "teleop-ros2-mirror: the system in ROS 2 naming (docs/ros2.md); absent: off")}},
      {f,
       "transport",
       "how every process of the deployment joins DDS (docs/transport.md)",
       {[] {
          Parameter p = integer("domain_id", 0, atLeast(0), atMost(232),
                                "DDS domain id (the default RTPS port mapping's range)");
          p.required = true;
          p.default_text.clear();
          return p;
        }(),
        file("profiles_file", true, "Fast DDS XML file of the participant profiles (transports, discovery)"),
        file("qos_file", false,
             "Fast DDS XML file of the topics' writer and reader QoS (default: qos.xml next to "
             "profiles_file)"),
        text("participant_profile", transport.participant_profile,
             "participant profile of profiles_file to create the participant from"),
        text("topic_prefix", transport.topic_prefix, "first part of every topic name"),
        section("impairment", false,
                "delay, jitter, loss of every datagram this process sends (docs/impairment.md)"),
        structured(
            "security", T::kAny, true,
            "'open' (no DDS Security: trusted networks only) or a map of the PKI files (docs/security.md)"),
        choice("open_scope", transport.open_scope, {"loopback", "network"},
               "with security 'open': loopback (this host only) or network (every interface, said "
               "explicitly)")}},
      {f,
       "transport.impairment",
       "network impairment of what each process sends (docs/impairment.md); off by default",
       {boolean("enabled", impairment.enabled, "off: the transports of the XML profile, unchanged"),
        number("delay_ms", impairment.delay_ms, "ms", atLeast(0), atMost(kMaxImpairmentDelayMs),
               "mean one-way delay"),
        number("jitter_ms", impairment.jitter_ms, "ms", atLeast(0), atMost(kMaxImpairmentDelayMs),
               "jitter around delay_ms (half-width: uniform; standard deviation: normal)"),
        choice("jitter_distribution", impairment.jitter_distribution, {"uniform", "normal"},
               "how the jitter is drawn"),
        number("loss_pct", impairment.loss_pct, "%", atLeast(0), atMost(100), "datagrams dropped"),
        number("duplicate_pct", impairment.duplicate_pct, "%", atLeast(0), atMost(100),
               "datagrams sent twice"),
        number("reorder_pct", impairment.reorder_pct, "%", atLeast(0), atMost(100),
               "datagrams that bypass the delay"),
        boolean("preserve_order", impairment.preserve_order, "hold datagrams so none overtakes another"),
        integer("seed", static_cast<int>(impairment.seed), atLeast(0), atMost(2147483647), "random seed"),
        integer("queue_capacity", static_cast<int>(impairment.queue_capacity), atLeast(1),
                atMost(kMaxImpairmentQueueCapacity), "datagrams held at most")}},
      {f,
       "transport.security",
       "DDS Security (docs/security.md): the PKI of the deployment",
       {choice("protection", "", {"encrypt", "sign"}, "what AES-GCM-GMAC does to data and discovery"),
        text("pki_dir", "",
             "PKI directory, relative to the deployment file (--pki-dir and $TELEOP_PKI_DIR override it)"),
        text("identity_ca", security.identity_ca, "relative to pki_dir"),
        text("permissions_ca", security.permissions_ca, "relative to pki_dir"),
        text("governance", security.governance, "relative to pki_dir"),
        text("certificate", security.certificate, "relative to pki_dir; {name} = the station's --name"),
        text("private_key", security.private_key, "relative to pki_dir; {name} = the station's --name"),
        text("permissions", security.permissions, "relative to pki_dir; {name} = the station's --name"),
        text("identity_crl", security.identity_crl,
             "relative to pki_dir; the identity CA's revocation list, required (make_pki.sh makes it)"),
        boolean("allow_shared_ca", security.allow_shared_ca,
                "accept one CA as identity CA and permissions CA (refused unless true)"),
        choice("purpose", security.purpose, {"production", "development"},
               "production: the PKI grants only transport.domain_id; development: the domains range "
               "(tests, benchmarks; read by deploy/security/make_pki.sh)"),
        structured("domains", T::kAny, false,
                   "[first, last] domain ids the permissions grant, purpose development only "
                   "(read by deploy/security/make_pki.sh)"),
        structured("identities", T::kAny, true, "station name: role, one certificate each")}},
      {f,
       "robots",
       "the two arms",
       {file("master", true, "master robot file (config/robots/wam.yaml)"),
        file("slave", true, "slave robot file (config/robots/titan.yaml)")}},
      {f,
       "master_station",
       "teleop-master",
       {number("rate_hz", master.rate_hz, "Hz", atLeast(1), atMost(10000),
               "JointState publish rate (the seed's 10 ms step)"),
        choice("driver", master.driver, {"sim", "replay", "plugin"},
               "the master arm's driver plugin (docs/drivers.md): sim: the scenario through the constrained "
               "IK; replay: a CSV; plugin: the one driver_plugin names"),
        file("replay_file", false, "replay driver: CSV t_ns,seq,q1..qN (required with driver: replay)"),
        file("constraints", true, "master IK / constraints file (config/master/wam_constraints.yaml)"),
        number("status_rate_hz", master.status_rate_hz, "Hz", atLeast(0.1), atMost(1000),
               "Status publish rate"),
        number("max_clock_skew_s", seconds(master.max_clock_skew), "s", atLeast(0), atMost(1),
               "operator commands stamped later than now + this are refused (all but ESTOP)"),
        section("realtime", false, "real-time settings of the process")}},
      {f,
       "mapper",
       "teleop-mapper: scale C, indexing, clutch",
       {number("scale_translation", mapping.scale_translation, "m/m", atLeast(mapping::kScaleMin),
               atMost(mapping::kScaleMax),
               "translation part of C (eq 4.3); SET_SCALE and teleopctl scale use the same range"),
        number("scale_rotation", mapping.scale_rotation, "rad/rad", atLeast(mapping::kScaleMin),
               atMost(mapping::kScaleMax),
               "rotation part of C (eq 4.3); SET_SCALE and teleopctl scale use the same range"),
        numbers("index_rpy_deg", 3, "[0, 0, 0]", "deg", std::nullopt, std::nullopt,
                "index rotation, master base in slave base: fixed-axis roll, pitch, yaw (R = Rz Ry Rx)"),
        structured("index_rotation", T::kAny, false,
                   "the same as a 3x3 rotation matrix [[r11, r12, r13], ...] (instead of index_rpy_deg)"),
        number("master_timeout_s", seconds(mapper.master_timeout), "s", atLeast(1e-3), atMost(10),
               "no master sample for this long: stop commanding"),
        text("slave_name", mapper.slave_name, "the slave station whose Status triggers re-anchoring"),
        number("status_rate_hz", mapper.status_rate_hz, "Hz", atLeast(0.1), atMost(1000),
               "Status publish rate"),
        boolean("cycle_on_reception", mapper.cycle_on_reception,
                "map a master sample on the DDS thread that delivered it; false: on the loop thread"),
        number("max_sample_age_s", seconds(mapper.max_sample_age), "s", atLeast(1e-3), atMost(10),
               "master and slave samples whose source is older than this are stale"),
        number("max_clock_skew_s", seconds(mapper.max_clock_skew), "s", atLeast(0), atMost(10),
               "samples stamped later than now + this are future-dated"),
        number("slave_state_max_age_s", seconds(mapper.slave_state_max_age), "s", atLeast(1e-3), atMost(10),
               "anchor only on a slave JointState that arrived this recently"),
        number("master_jump_burst_s", seconds(mapper.master_jump_burst), "s", atLeast(0), atMost(1),
               "master samples may arrive bunched over this much time: the jump budget's burst (+1 mrad)"),
        number("master_jump_factor", mapper.master_jump_factor, "", atLeast(1), atMost(100),
               "master joints may travel at most velocity_max * this per second of arrival time (plus one "
               "burst)"),
        section("realtime", false, "real-time settings of the process")}},
      // Safety bounds (docs/safety.md): each range is what a real cell could need, so that no
      // deployment file can switch a bound off (issue 20); the station warns at start for a bound
      // set more than kLooseBoundFactor times looser than its default (slave_station/bound_warnings.cpp).
      {f,
       "slave_station",
       "teleop-slave: IK, safety limits, driver (docs/safety.md)",
       {number("rate_hz", slave.rate_hz, "Hz", atLeast(1), atMost(10000),
               "control and JointState publish rate"),
        section("ik", false, "the slave IK"),
        number("command_timeout_s", seconds(slave.command_timeout), "s", atLeast(1e-3), atMost(2),
               "no valid command for this long (monotonic): hold still"),
        number("max_command_age_s", seconds(slave.max_command_age), "s", atLeast(1e-3), atMost(2),
               "commands whose master sample is older are stale"),
        number("max_resume_jump_m", slave.max_resume_jump_m, "m", atLeast(0), atMost(0.05),
               "after a hold, a target farther than this from the EE is refused"),
        choice("driver", slave.driver, {"sim", "kinematic", "plugin"},
               "the arm's driver plugin (docs/drivers.md): sim: hydraulic-like lag; kinematic: no lag (the "
               "seed's simulation); plugin: the one driver_plugin names"),
        number("time_constant_s", slave.time_constant_s, "s", atLeast(0), atMost(10),
               "sim: first-order lag of each joint"),
        number("status_rate_hz", slave.status_rate_hz, "Hz", atLeast(0.1), atMost(1000),
               "Status publish rate"),
        boolean("cycle_on_reception", slave.cycle_on_reception,
                "run a command's cycle (IK, driver) on the DDS thread that delivered it; false: on the loop "
                "thread"),
        number("max_cycle_rate_hz", slave.max_cycle_rate_hz, "Hz", atLeast(1), atMost(10000),
               "ceiling of the control rate, >= rate_hz, on average: faster commands are coalesced"),
        integer("max_cycle_burst", slave.max_cycle_burst, atLeast(1), atMost(100),
                "cycles the ceiling lets run back to back (bunched commands each get one)"),
        number("max_clock_skew_s", seconds(slave.max_clock_skew), "s", atLeast(0), atMost(1),
               "commands stamped later than now + this are future-dated"),
        number("max_resume_angle_rad", slave.max_resume_angle_rad, "rad", atLeast(0), atMost(0.5),
               "after a hold, a target rotated more than this from the EE is refused"),
        number(
            "max_ee_speed_m_s", slave.max_ee_speed_m_s, "m/s", atLeast(1e-3), atMost(1),
            "commanded EE linear speed bound (token bucket over monotonic time, never refilled by a resume)"),
        number("max_ee_angular_speed_rad_s", slave.max_ee_angular_speed_rad_s, "rad/s", atLeast(1e-3),
               atMost(3), "commanded EE angular speed bound"),
        number("ee_burst_s", seconds(slave.ee_burst), "s", atLeast(0), atMost(0.5),
               "the target may run ahead of the speed bounds by this much time"),
        number("max_tracking_error_m", slave.max_tracking_error_m, "m", atLeast(1e-4), atMost(0.25),
               "target farther than this from the set-point EE: hold"),
        numbers("workspace_min_m", 3,
                vector3Text(slave.workspace_min_m[0], slave.workspace_min_m[1], slave.workspace_min_m[2]),
                "m", atLeast(-kMaxWorkspaceM), atMost(kMaxWorkspaceM),
                "target box, slave base frame: lower corner (below workspace_max_m)"),
        numbers("workspace_max_m", 3,
                vector3Text(slave.workspace_max_m[0], slave.workspace_max_m[1], slave.workspace_max_m[2]),
                "m", atLeast(-kMaxWorkspaceM), atMost(kMaxWorkspaceM),
                "target box, slave base frame: upper corner"),
        number("max_joint_divergence_rad", slave.max_joint_divergence_rad, "rad", atLeast(1e-3), atMost(0.5),
               "a measured joint this far from its set-point for divergence_fault_s latches a fault "
               "(STATION_FAULT, joint_divergence; cleared by RESET)"),
        number("divergence_fault_s", seconds(slave.divergence_fault_time), "s", atLeast(0.01), atMost(2),
               "how long the divergence must last"),
        integer("breach_fault_count", slave.breach_fault_count, atLeast(1), atMost(slave::kMaxBreachFaultCount),
                "this many refused-unsafe commands (too fast, outside workspace, tracking error) within "
                "breach_fault_window_s latch a fault (repeated_breaches; cleared by RESET)"),
        number("breach_fault_window_s", seconds(slave.breach_fault_window), "s", atLeast(0.1), atMost(600),
               "the window of breach_fault_count"),
        numbers("sim_start_deg", 0, "-", "deg", atLeast(-720), atMost(720),
                "test use, sim and kinematic drivers: the simulated arm's start joints, one per slave joint, "
                "within "
                "its limits (default: the robot file's initial_deg); the set-point starts there too"),
        integer("sim_jam_joint", slave.sim_jam_joint, atLeast(0), atMost(kin::kMaxJoints),
                "test use, sim and kinematic drivers: joint q1..qN that freezes (a stuck valve) "
                "sim_jam_after_s after "
                "the arm first moves; 0: none"),
        number("sim_jam_after_s", slave.sim_jam_after_s, "s", atLeast(0), atMost(3600),
               "test use: when the sim_jam_joint freezes, in driver time after the arm's first motion"),
        section("driver_thread", false,
                "the driver's calls on a thread of their own, at their own rate and real-time settings "
                "(docs/drivers.md); absent: in the station's loop"),
        section("realtime", false, "real-time settings of the process")}},
      {f, "slave_station.ik", "the slave IK (docs/ik_slave.md); a scenario's slave_ik overrides these keys",
       slaveIkKeys()},
      {f, "master_station.realtime", kRealtimeDescription, realtimeKeys()},
      {f, "mapper.realtime", kRealtimeDescription, realtimeKeys()},
      {f, "slave_station.realtime", kRealtimeDescription, realtimeKeys()},
      {f,
       "ros2_mirror",
       "the ROS 2 mirror: a read-only observer republishing joint states, EE poses, the commanded target, "
       "TF, "
       "the robots' URDF and the stations' state in ROS 2 naming on an open DDS domain of its own "
       "(docs/ros2.md)",
       {boolean("enabled", mirror.enabled,
                "the deployment allows teleop-ros2-mirror (it refuses to start otherwise)"),
        integer("domain_id", mirror.domain_id, atLeast(0), atMost(232),
                "the mirror's DDS domain (ROS_DOMAIN_ID of the ROS 2 tools); not transport.domain_id"),
        number("rate_hz", mirror.rate_hz, "Hz", atLeast(1), atMost(200),
               "republish rate: the newest sample of each stream per period"),
        text("namespace", mirror.ros_namespace,
             "ROS 2 namespace of the topics, rt/<namespace>/... (a leading / is allowed; / alone: none); tf, "
             "tf_static and diagnostics are global"),
        numbers("master_base_offset_m", 3,
                vector3Text(mirror.master_base_offset_m[0], mirror.master_base_offset_m[1],
                            mirror.master_base_offset_m[2]),
                "m", atLeast(-kMaxWorkspaceM), atMost(kMaxWorkspaceM),
                "display only: the master base in the TF frame 'world' (the slave base); rotated by the "
                "index rotation")}},
      {f, "slave_station.driver_thread",
       "the slave driver's own thread: it reads the arm and writes the station's newest set-point every "
       "period, decoupled from the station's loop and DDS (docs/drivers.md)",
       driverThreadKeys()},
  };
  // Both stations drive their arm through a driver plugin: its keys follow the driver key.
  for (ParameterSection& section : sections) {
    const bool is_master = section.path == "master_station", is_slave = section.path == "slave_station";
    if (!is_master && !is_slave) continue;
    const std::vector<Parameter> keys = is_master
                                            ? driverPluginKeys(master.driver_max_age, master.driver_max_call)
                                            : driverPluginKeys(slave.driver_max_age, slave.driver_max_call);
    auto driver = std::find_if(section.parameters.begin(), section.parameters.end(),
                               [](const Parameter& p) { return p.key == "driver"; });
    section.parameters.insert(driver + 1, keys.begin(), keys.end());
  }
  return sections;
}

// ---- scenario file ---------------------------------------------------------------------------

std::vector<ParameterSection> scenarioSections() {
  const ScenarioConfig s;
  const std::string f = "scenario";
  return {
      {f,
       "",
       "a chapter 6 experiment or the demo (config/scenarios/)",
       {text("name", "", "scenario name"), text("description", "-", "what it shows"),
        text("seed_reference", "-", "where in the seed, e.g. \"6.1.3, Fig 6.15-6.19\""),
        number("time_step_s", s.time_step_s, "s", atLeast(1e-4), atMost(1),
               "the master's step (the seed's 10 ms)"),
        number("start_delay_s", s.start_delay_s, "s", atLeast(0), atMost(60),
               "hold before the motion starts"),
        number("settle_s", s.settle_s, "s", atLeast(0), atMost(60), "hold after the motion ends"),
        structured("trajectory", T::kList, true, "1 to 100 straight segments of the master EE"),
        choice("constraint", "", {"none", "joint_limit", "obstacle", "jvlc"},
               "the constraint that resolves the master's redundancy"),
        choice("master_law", "-", {"transpose", "dls"}, "master IK law (default: the constraints file's)"),
        section("slave_ik", false, "overrides of the deployment's slave_station.ik keys"),
        choice("slave_driver", "-", {"sim", "kinematic"},
               "the slave driver the experiment needs, applied over the deployment's slave_station.driver "
               "(kinematic: the seed's simulation without servo lag); default: the deployment's"),
        numbers("master_initial_deg", 7, "-", "deg", std::nullopt, std::nullopt,
                "the master's start configuration (default: the robot file's initial_deg)")}},
      {f,
       "trajectory[]",
       "one straight segment: constant linear velocity, orientation held",
       {numbers("velocity_m_s", 3, "", "m/s", std::nullopt, std::nullopt,
                "WAM base frame; at most 0.5 m/s (an operator-like speed)"),
        requiredNumber("duration_s", "s", atLeast(0), atMost(600), "how long")}},
      {f, "slave_ik", "slave IK overrides, applied over the deployment's slave_station.ik", slaveIkKeys()},
  };
}

// ---- robot file ------------------------------------------------------------------------------

std::vector<ParameterSection> robotSections() {
  const std::string f = "robot";
  Parameter joint = integer("joint", 1, atLeast(1), atMost(kin::kMaxJoints),
                            "joint number q1..qN in table order; absent: a fixed row");
  joint.default_text = "-";
  Parameter initial = numbers("initial_deg", 0, "", "deg", std::nullopt, std::nullopt,
                              "initial configuration, one per joint, within the limits");
  return {
      {f,
       "",
       "a robot (config/robots/): D-H table, joint limits, initial configuration",
       {text("name", "", "robot name"), structured("dh", T::kList, true, "D-H rows, base to EE"),
        structured("joints", T::kList, true, "one entry per joint row"), initial}},
      {f,
       "dh[]",
       "one D-H row (Table 3.1 of the seed for the WAM)",
       {text("frame", "", "frame name"),
        requiredNumber("a", "m", atLeast(-kMaxDhLength), atMost(kMaxDhLength), "link length"),
        structured("alpha", T::kAngle, true, "link twist [rad], a number or an expression of pi"),
        requiredNumber("d", "m", atLeast(-kMaxDhLength), atMost(kMaxDhLength), "link offset"),
        [] {
          Parameter p = structured("theta_offset", T::kAngle, false, "joint angle offset [rad]");
          p.default_text = "0";
          return p;
        }(),
        joint}},
      {f,
       "joints[]",
       "limits of one joint",
       {text("name", "", "joint name"),
        requiredNumber("position_min_deg", "deg", atLeast(-720), atMost(720), "lower position limit"),
        requiredNumber("position_max_deg", "deg", atLeast(-720), atMost(720),
                       "upper position limit, above the lower"),
        requiredNumber("velocity_max_deg_s", "deg/s", atLeast(1e-3), atMost(3600), "velocity limit"),
        [] {
          Parameter p =
              number("acceleration_max_deg_s2", 0.0, "deg/s^2", atLeast(1e-3), atMost(36000),
                     "acceleration limit; the slave station needs it for every joint of its robot (it "
                     "bounds every set-point's acceleration) and refuses to start without it");
          p.default_text = "-";
          return p;
        }()}},
  };
}

// ---- constraints file (master IK) --------------------------------------------------------------

/// The activation-rule keys of one constraint, bounds from its kRuleRanges. `to_file` converts
/// the struct's unit to the file's (the joint limit's margins are degrees in the file).
template <class Params>
std::vector<Parameter> activationRuleKeys(const Params& d, const std::string& unit, double to_file) {
  const ik::ActivationRuleRanges& r = Params::kRuleRanges;
  const std::string suffix = unit == "deg" ? "_deg" : "";
  return {
      number("activation_margin" + suffix, d.activation_margin * to_file, unit,
             r.activation_margin.scaled(to_file), "margin at which the row switches in (<= 0)"),
      number("release_margin" + suffix, d.release_margin * to_file, unit, r.release_margin.scaled(to_file),
             "margin above which the row is always released"),
      number("gain", d.gain, "", r.gain, "K entry of the added row"),
      number("correction_limit" + suffix, d.correction_limit * to_file, unit,
             r.correction_limit.scaled(to_file), "largest violation fed to the row; 0: no clamp"),
      number("blend_width" + suffix, d.blend_width * to_file, unit, r.blend_width.scaled(to_file),
             "activation blend: margin over which the row's weight rises"),
  };
}

void append(std::vector<Parameter>& to, const std::vector<Parameter>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

std::vector<ParameterSection> constraintSections() {
  using M = ik::MasterIkParams;
  using JL = ik::JointLimitConstraintParams;
  using OB = ik::ObstacleConstraintParams;
  using JV = ik::JointVolumeConstraintParams;
  const M d;
  const std::string f = "constraints";
  std::vector<Parameter> joint_limit{
      boolean("enabled", d.joint_limit.enabled, "a scenario's constraint key enables exactly one"),
      integer("joint_index", d.joint_limit.joint_index, JL::kJointIndexRange,
              "constrained joint, 0-based (1 = q2)"),
      choice("side", ik::toString(d.joint_limit.side), {"lower", "upper"}, "which limit is guarded"),
      number("limit_deg", d.joint_limit.limit * kRadToDeg, "deg", JL::kLimitRange.scaled(kRadToDeg),
             "the limit (the seed's -30 deg)"),
      number("threshold_deg", d.joint_limit.threshold * kRadToDeg, "deg",
             JL::kThresholdRange.scaled(kRadToDeg),
             "d_hat_q (eq 4.22): the joint is held at limit + threshold"),
  };
  append(joint_limit, activationRuleKeys(d.joint_limit, "deg", kRadToDeg));
  std::vector<Parameter> obstacle{
      boolean("enabled", d.obstacle.enabled, "a scenario's constraint key enables exactly one"),
      numbers("centre_base", 3,
              vector3Text(d.obstacle.centre_base.x(), d.obstacle.centre_base.y(), d.obstacle.centre_base.z()),
              "m", std::nullopt, std::nullopt, "c: centre of the spherical obstacle, WAM base frame"),
      number("radius", d.obstacle.radius, "m", OB::kRadiusRange, "d_hat_o: the sphere's radius (8 in)"),
      integer("line_frame", d.obstacle.line_frame, OB::kLineFrameRange,
              "frame whose origin, with the base's, defines the upper-arm line"),
      number("point_distance", d.obstacle.point_distance, "m", OB::kPointDistanceRange,
             "avoiding point's distance along that line"),
  };
  append(obstacle, activationRuleKeys(d.obstacle, "m", 1.0));
  std::vector<Parameter> joint_volume{
      boolean("enabled", d.joint_volume.enabled, "a scenario's constraint key enables exactly one"),
      integer("frame", d.joint_volume.frame, JV::kFrameRange,
              "frame whose origin stays inside the sphere (3: joint four)"),
      number("radius", d.joint_volume.radius, "m", JV::kRadiusRange, "d_hat_o (6 in)"),
  };
  append(joint_volume, activationRuleKeys(d.joint_volume, "m", 1.0));
  return {
      {f,
       "",
       "the master's constrained closed-loop IK (config/master/, docs/ik_master.md)",
       {choice("law", ik::toString(d.law), {"transpose", "dls"},
               "transpose: eq 4.31, the seed's; dls: eq 4.11 on J_e"),
        number("alpha", d.alpha, "", M::kAlphaRange, "alpha of eq 4.31"),
        number("position_gain", d.position_gain, "1/s", M::kPositionGainRange,
               "K entries of the 3 position rows"),
        number("orientation_gain", d.orientation_gain, "1/s", M::kOrientationGainRange,
               "K entries of the 3 orientation rows"),
        integer("substeps", d.substeps, M::kSubstepsRange, "integration sub-steps per cycle"),
        number("damping", d.damping, "m", M::kDampingRange, "lambda of the dls law"),
        number("constraint_weight", d.constraint_weight, "", M::kConstraintWeightRange,
               "dls law: weight of the active constraint row"),
        number("velocity_limit_scale", d.velocity_limit_scale, "", M::kVelocityLimitScaleRange,
               "joint speeds capped at this fraction of the robot's velocity limits"),
        number("max_ee_speed", d.max_ee_speed, "m/s", M::kMaxEeSpeedRange,
               "EE speed bound in every sub-step; 0: none"),
        choice("activation", ik::toString(d.activation), {"switch", "blend"},
               "how constraint rows are switched in"),
        number("position_tolerance", d.position_tolerance, "m", M::kPositionToleranceRange,
               "converged below this EE position error"),
        number("orientation_tolerance", d.orientation_tolerance, "rad", M::kOrientationToleranceRange,
               "converged below this EE orientation error"),
        section("joint_limit", false, "joint-limit avoidance (4.3.2, eqs 4.22-4.24)"),
        section("obstacle", false, "obstacle avoidance (4.3.3, eqs 4.25-4.28)"),
        section("joint_volume", false, "joint volume limitation constraint (4.3.4)")}},
      {f, "joint_limit", "joint-limit avoidance (chapter 6.1.1)", joint_limit},
      {f, "obstacle", "obstacle avoidance by one point on the upper arm (chapter 6.1.2)", obstacle},
      {f, "joint_volume", "JVLC: joint four's centre within a sphere around its start (chapter 6.1.3)",
       joint_volume},
  };
}

const char* typeName(const Parameter& p) {
  switch (p.type) {
    case T::kNumber:
      return "number";
    case T::kInteger:
      return "integer";
    case T::kBoolean:
      return "boolean";
    case T::kText:
      return "text";
    case T::kChoice:
      return "choice";
    case T::kAngle:
      return "angle";
    case T::kNumbers:
      return "numbers";
    case T::kFile:
      return "file";
    case T::kSection:
      return "map";
    case T::kList:
      return "list";
    case T::kAny:
      return "map or text";
  }
  return "";
}

std::string cell(std::string text) {
  for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
    text.replace(at, 1, "\\|");
  return text;
}

}  // namespace

const std::vector<ParameterSection>& parameterTable() {
  static const std::vector<ParameterSection> table = [] {
    std::vector<ParameterSection> all;
    for (auto&& sections : {deploymentSections(), scenarioSections(), robotSections(), constraintSections()})
      all.insert(all.end(), sections.begin(), sections.end());
    return all;
  }();
  return table;
}

const ParameterSection& parameterSection(const std::string& file, const std::string& path) {
  for (const ParameterSection& s : parameterTable()) {
    if (s.file == file && s.path == path) return s;
  }
  throw std::logic_error("no config section '" + path + "' declared for " + file + " files");
}

const Parameter& parameter(const std::string& file, const std::string& path, const std::string& key) {
  return parameterSection(file, path).at(key);
}

std::string parameterTableMarkdown() {
  std::ostringstream out;
  out << "# Configuration parameters\n\n"
      << "Generated from common/config/src/parameter_table.cpp by `build/bin/teleop-params --markdown`; do "
         "not\n"
      << "edit by hand (the test `parameters_doc` fails when this file is not what the table gives).\n"
      << "Ranges: `[a, b]` includes both ends, `(a, b]` excludes a. Default `-`: the key is optional\n"
      << "and has no default value (see its description); no default: the key is required. Every\n"
      << "error names file, line, key and value: `file:line:col: key 'k': value V is out of range\n"
      << "(expected a number in [a, b])`.\n\n"
      << "## Files built on a base\n\n"
      << "Any of these files may start from another one: a top-level `base: PATH` (relative to the\n"
      << "file) makes each map of the file a set of changes to the same map of the base file, key by\n"
      << "key, to any depth. A scalar or a list replaces the base's value, and `key: ~` removes it.\n"
      << "A value keeps the file that set it: its errors name that file and line, and a relative path\n"
      << "in it is relative to that file. Chains of up to " << ConfigNode::kMaxBaseDepth
      << " files; a loop is an error. The deployments of\n"
      << "config/deployments/ all start from `shared/stations.yaml` and change only what differs.\n";
  std::string file;
  for (const ParameterSection& s : parameterTable()) {
    if (s.file != file) {
      file = s.file;
      out << "\n## " << file << " files\n";
    }
    out << "\n### " << (s.path.empty() ? "top level" : "`" + s.path + "`") << "\n\n"
        << s.description << ".\n\n"
        << "| key | type | default | unit | expected | description |\n"
        << "|---|---|---|---|---|---|\n";
    for (const Parameter& p : s.parameters) {
      out << "| `" << p.key << "` | " << typeName(p) << " | "
          << (p.required                                        ? std::string("(required)")
              : p.default_text.empty() || p.default_text == "-" ? std::string("-")
                                                                : "`" + cell(p.default_text) + "`")
          << " | " << p.unit << " | " << cell(p.expected()) << " | " << cell(p.description) << " |\n";
    }
  }
  return out.str();
}

}  // namespace teleop::config
