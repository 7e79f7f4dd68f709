// The one declaration of every key of the deployment, scenario, robot and constraints files:
// type, default, unit, bounds, meaning. Defaults are taken from the structs the keys fill (so a
// struct's initialiser is the default, stated once); bounds live here, except those of the IK
// params, whose numeric keys are declared in field lists next to their structs (k...Fields in
// common/ik, also checked by validate()) and this table publishes. To change what a file may hold, edit that one declaration; docs/parameters.md is
// generated from it (teleop-params --markdown).
#include "teleop/config/parameter_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "number_text.hpp"
#include "teleop/config/config_node.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/parameter_reader.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/driver/driver_thread.hpp"
#include "teleop/ik/enum_words.hpp"
#include "teleop/ik/master_ik_params.hpp"
#include "teleop/ik/slave_ik_params.hpp"
#include "teleop/kinematics/chain_model.hpp"
#include "teleop/mapping/mapping_params.hpp"
#include "teleop/transport/participant_defaults.hpp"

namespace teleop::config {
namespace {

using T = ParameterType;
using ik::kRadToDeg;  // the IK field lists' degree conversion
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

Parameter section(std::string key, bool required, std::string description) {
  return structured(std::move(key), T::kSection, required, std::move(description));
}

std::string vector3Text(double x, double y, double z) {
  return "[" + formatNumber(x) + ", " + formatNumber(y) + ", " + formatNumber(z) + "]";
}

/// The words of an enum, from its one table (next to it).
template <class E, std::size_t N>
std::vector<std::string> wordsOf(const words::EnumWord<E> (&table)[N]) {
  std::vector<std::string> listed;
  for (const words::EnumWord<E>& entry : table) listed.emplace_back(entry.word);
  return listed;
}

// The rows of a section that fills a struct S: each binds its key to S's field (`member`, of S or
// of a base S derives from), takes its default from S's initialiser and is read by
// ParameterReader::readDeclared, so a key is declared in its row alone.
template <class S>
class Fields {
 public:
  template <class M, class B>
  Parameter number(M B::*member, std::string key, std::string unit, Bound min, Bound max,
                   std::string description) const {
    return bind(member, config::number(std::move(key), asNumber(defaults_.*member), std::move(unit), min, max,
                                       std::move(description)));
  }
  template <class M, class B>
  Parameter number(M B::*member, std::string key, std::string unit, const ik::ParamRange& range,
                   std::string description) const {
    return number(member, std::move(key), std::move(unit), lowerOf(range), upperOf(range),
                  std::move(description));
  }
  template <class M, class B>
  Parameter integer(M B::*member, std::string key, Bound min, Bound max, std::string description) const {
    return bind(member, config::integer(std::move(key), static_cast<int>(defaults_.*member), min, max,
                                        std::move(description)));
  }
  template <class M, class B>
  Parameter integer(M B::*member, std::string key, const ik::ParamRange& range,
                    std::string description) const {
    return integer(member, std::move(key), lowerOf(range), upperOf(range), std::move(description));
  }
  template <class B>
  Parameter boolean(bool B::*member, std::string key, std::string description) const {
    return bind(member, config::boolean(std::move(key), defaults_.*member, std::move(description)));
  }
  template <class B>
  Parameter text(std::string B::*member, std::string key, std::string description) const {
    return bind(member, config::text(std::move(key), defaults_.*member, std::move(description)));
  }
  template <class B>
  Parameter choice(std::string B::*member, std::string key, std::vector<std::string> words,
                   std::string description) const {
    return bind(member,
                config::choice(std::move(key), defaults_.*member, std::move(words), std::move(description)));
  }
  /// The row of a field declared with its struct (ik::NumericField: key, unit, range, meaning).
  Parameter declared(const ik::NumericField<S>& field) const {
    if (field.degrees) return degrees(field.number, field.key, field.range, field.description);
    return field.number ? number(field.number, field.key, field.unit, field.range, field.description)
                        : integer(field.integer, field.key, field.range, field.description);
  }
  /// An enum field: its words are those of `table`, the enum's one table.
  template <class E, class B, std::size_t N>
  Parameter choice(E B::*member, std::string key, const words::EnumWord<E> (&table)[N],
                   std::string description) const {
    Parameter p = config::choice(key, words::wordOf(defaults_.*member, table), wordsOf(table),
                                 std::move(description));
    p.read_into = [member, key, &table](const ParameterReader& r, void* target) {
      if (!r.has(key)) return;
      // One of the words: checked by the reader.
      if (const auto value = words::valueOf(r.text(key), table)) static_cast<S*>(target)->*member = *value;
    };
    p.bound_to = &typeid(S);
    return p;
  }
  template <class B>
  Parameter file(std::string B::*member, std::string key, bool required, std::string description) const {
    return bind(member, config::file(std::move(key), required, std::move(description)));
  }
  template <class B>
  Parameter numbers(std::array<double, 3> B::*member, std::string key, std::string unit,
                    std::optional<Bound> min, std::optional<Bound> max, std::string description) const {
    const std::array<double, 3>& d = defaults_.*member;
    return bind(member, config::numbers(std::move(key), 3, vector3Text(d[0], d[1], d[2]), std::move(unit),
                                        min, max, std::move(description)));
  }
  template <class B>
  Parameter numbers(Eigen::Vector3d B::*member, std::string key, std::string unit, std::optional<Bound> min,
                    std::optional<Bound> max, std::string description) const {
    const Eigen::Vector3d& d = defaults_.*member;
    return bind(member, config::numbers(std::move(key), 3, vector3Text(d.x(), d.y(), d.z()), std::move(unit),
                                        min, max, std::move(description)));
  }
  /// A field in radians whose key is in degrees (unit "deg").
  template <class B>
  Parameter degrees(double B::*member, std::string key, const ik::ParamRange& radians_range,
                    std::string description) const {
    Parameter p = config::number(key, defaults_.*member * kRadToDeg, "deg", radians_range.scaled(kRadToDeg),
                                 std::move(description));
    p.read_into = [member, key](const ParameterReader& r, void* target) {
      r.readDegrees(key, static_cast<S*>(target)->*member);
    };
    p.bound_to = &typeid(S);
    return p;
  }

 private:
  static double asNumber(double v) { return v; }
  static double asNumber(std::chrono::nanoseconds d) { return seconds(d); }

  template <class M, class B>
  static Parameter bind(M B::*member, Parameter p) {
    static_assert(std::is_base_of_v<B, S>, "the field is not S's");
    p.read_into = [member, key = p.key](const ParameterReader& r, void* target) {
      r.read(key, static_cast<S*>(target)->*member);
    };
    p.bound_to = &typeid(S);
    return p;
  }

  const S defaults_{};
};

// driver: plugin's four keys, the same in both stations' sections (docs/drivers.md).
template <class S>
std::vector<Parameter> driverPluginKeys(const Fields<S>& f) {
  return {text("driver_plugin", "",
               "driver: plugin: a plugin name (lib<name>.so on the driver search path) or the plugin's path, "
               "relative to this file (required with driver: plugin)"),
          structured("driver_params", T::kAny, false,
                     "driver: plugin: a map of the plugin's own params (scalars), given to it as text"),
          f.number(&S::driver_max_age, "driver_max_age_s", "s", atLeast(1e-3), atMost(1),
                   "a driver measurement older than this when read is a driver fault"),
          f.number(&S::driver_max_call, "driver_max_call_s", "s", atLeast(1e-3), atMost(1),
                   "a driver read or write that takes longer is a driver fault")};
}

// ---- deployment file -----------------------------------------------------------------------

std::vector<Parameter> slaveIkKeys() {
  using S = ik::SlaveIkParams;
  const Fields<S> f;
  std::vector<Parameter> keys{
      f.choice(&S::method, "method", ik::kSlaveIkMethodWords,
               "update rule: pseudo-inverse (4.2.1), damped least squares (eq 4.11), Jacobian transpose (eq "
               "4.18), "
               "adaptive damping"),
  };
  for (const auto& field : ik::kSlaveIkFields) keys.push_back(f.declared(field));
  return keys;
}

const char* const kRealtimeDescription =
    "optional real-time settings of the station's process, applied before it joins DDS (its DDS threads "
    "inherit "
    "them); each one it may not use is a warning and the station runs without it (docs/deployment.md)";

std::vector<Parameter> realtimeKeys() {
  using R = RealtimeSettings;
  const Fields<R> f;
  return {
      f.integer(
          &R::priority, "priority", atLeast(0), atMost(98),
          "SCHED_FIFO priority of the process's threads; 0: normal scheduling. The kernel's RT throttling "
          "(sched_rt_runtime_us) keeps a share of every core for the rest of the host"),
      structured("cpus", T::kAny, false, "CPU indices (0..1023) the process may run on; absent or []: any"),
      f.boolean(&R::lock_memory, "lock_memory", "mlockall: every page of the process stays in memory")};
}

std::vector<Parameter> driverThreadKeys() {
  using D = driver::DriverThreadSettings;
  const Fields<D> f;
  return {
      f.number(&D::rate_hz, "rate_hz", "Hz", atLeast(10), atMost(20000),
               "the driver thread's rate: a read and a write of the newest set-point per period"),
      f.integer(
          &D::priority, "priority", atLeast(0), atMost(98),
          "SCHED_FIFO priority of the driver thread; 0: the process's scheduling (normal unless its realtime "
          "section sets a priority); a warning if not allowed"),
      structured("cpus", T::kAny, false,
                 "CPU indices (0..1023) the driver thread may run on; absent or []: the process's CPUs"),
      f.number(&D::setpoint_max_age, "setpoint_max_age_s", "s", atLeast(1e-3), atMost(1),
               "a set-point the station wrote longer ago is not written again (a stopped station loop "
               "leaves the arm to its own command timeout); at least two station cycles (2 / rate_hz)")};
}

std::vector<ParameterSection> deploymentSections() {
  using MS = MasterStationConfig;
  using MP = MapperConfig;
  using SS = SlaveStationConfig;
  using TS = TransportSettings;
  using IS = transport::ImpairmentParams;
  using SE = SecuritySettings;
  using RM = Ros2MirrorSettings;
  using FF = bilateral::ForceFeedbackParams;
  const Fields<MS> fm;
  const Fields<MP> fp;
  const Fields<SS> fs;
  const Fields<TS> ft;
  const Fields<IS> fi;
  const Fields<SE> fe;
  const Fields<RM> fr;
  const Fields<FF> ff;
  const Fields<DeploymentConfig> fd;
  const mapping::MappingParams mapping;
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
                "teleop-ros2-mirror: the system in ROS 2 naming (docs/ros2.md); absent: off"),
        section("force_feedback", false,
                "bilateral teleoperation: the slave's contact force to the operator (docs/bilateral.md); "
                "absent: off")}},
      {f,
       "transport",
       "how every process of the deployment joins DDS (docs/transport.md)",
       {[&] {
          Parameter p = ft.integer(&TS::domain_id, "domain_id", atLeast(0), atMost(transport::kMaxDomainId),
                                   "DDS domain id (the default RTPS port mapping's range)");
          p.required = true;
          p.default_text.clear();
          return p;
        }(),
        ft.file(&TS::profiles_file, "profiles_file", true,
                "Fast DDS XML file of the participant profiles (transports, discovery)"),
        ft.file(&TS::qos_file, "qos_file", false,
                "Fast DDS XML file of the topics' writer and reader QoS (default: qos.xml next to "
                "profiles_file)"),
        ft.text(&TS::participant_profile, "participant_profile",
                "participant profile of profiles_file to create the participant from"),
        ft.text(&TS::topic_prefix, "topic_prefix", "first part of every topic name"),
        section("impairment", false,
                "delay, jitter, loss of every datagram this process sends (docs/impairment.md)"),
        structured(
            "security", T::kAny, true,
            "'open' (no DDS Security: trusted networks only) or a map of the PKI files (docs/security.md)"),
        ft.choice(&TS::open_scope, "open_scope", {"loopback", "network"},
                  "with security 'open': loopback (this host only) or network (every interface, said "
                  "explicitly)")}},
      {f,
       "transport.impairment",
       "network impairment of what each process sends (docs/impairment.md); off by default",
       {fi.boolean(&IS::enabled, "enabled", "off: the transports of the XML profile, unchanged"),
        fi.number(&IS::delay_ms, "delay_ms", "ms", atLeast(0), atMost(IS::kMaxDelayMs),
                  "mean one-way delay"),
        fi.number(&IS::jitter_ms, "jitter_ms", "ms", atLeast(0), atMost(IS::kMaxDelayMs),
                  "jitter around delay_ms (half-width: uniform; standard deviation: normal)"),
        fi.choice(&IS::jitter_distribution, "jitter_distribution", transport::kJitterDistributionWords,
                  "how the jitter is drawn"),
        fi.number(&IS::loss_pct, "loss_pct", "%", atLeast(0), atMost(IS::kMaxPct), "datagrams dropped"),
        fi.number(&IS::duplicate_pct, "duplicate_pct", "%", atLeast(0), atMost(IS::kMaxPct),
                  "datagrams sent twice"),
        fi.number(&IS::reorder_pct, "reorder_pct", "%", atLeast(0), atMost(IS::kMaxPct),
                  "datagrams that bypass the delay"),
        fi.boolean(&IS::preserve_order, "preserve_order", "hold datagrams so none overtakes another"),
        fi.integer(&IS::seed, "seed", atLeast(0), atMost(2147483647), "random seed"),
        fi.integer(&IS::queue_capacity, "queue_capacity", atLeast(IS::kMinQueueCapacity),
                   atMost(IS::kMaxQueueCapacity),
                   "datagrams held at most")}},
      {f,
       "transport.security",
       "DDS Security (docs/security.md): the PKI of the deployment",
       {fe.choice(&SE::protection, "protection", {"encrypt", "sign"},
                  "what AES-GCM-GMAC does to data and discovery"),
        text("pki_dir", "",
             "PKI directory, relative to the deployment file (--pki-dir and $TELEOP_PKI_DIR override it)"),
        fe.text(&SE::identity_ca, "identity_ca", "relative to pki_dir"),
        fe.text(&SE::permissions_ca, "permissions_ca", "relative to pki_dir"),
        fe.text(&SE::governance, "governance", "relative to pki_dir"),
        fe.text(&SE::certificate, "certificate", "relative to pki_dir; {name} = the station's --name"),
        fe.text(&SE::private_key, "private_key", "relative to pki_dir; {name} = the station's --name"),
        fe.text(&SE::permissions, "permissions", "relative to pki_dir; {name} = the station's --name"),
        fe.text(&SE::identity_crl, "identity_crl",
                "relative to pki_dir; the identity CA's revocation list, required (make_pki.sh makes it)"),
        fe.boolean(&SE::allow_shared_ca, "allow_shared_ca",
                   "accept one CA as identity CA and permissions CA (refused unless true)"),
        fe.choice(&SE::purpose, "purpose", {"production", "development"},
                  "production: the PKI grants only transport.domain_id; development: the domains range "
                  "(tests, benchmarks; read by deploy/security/make_pki.sh)"),
        structured("domains", T::kAny, false,
                   "[first, last] domain ids the permissions grant, purpose development only "
                   "(read by deploy/security/make_pki.sh)"),
        structured("identities", T::kAny, true, "station name: role, one certificate each")}},
      {f,
       "robots",
       "the two arms",
       {fd.file(&DeploymentConfig::master_robot_file, "master", true,
                "master robot file (config/robots/wam.yaml)"),
        fd.file(&DeploymentConfig::slave_robot_file, "slave", true,
                "slave robot file (config/robots/titan.yaml)")}},
      {f,
       "master_station",
       "teleop-master",
       {fm.number(&MS::rate_hz, "rate_hz", "Hz", atLeast(1), atMost(10000),
                  "JointState publish rate (the seed's 10 ms step)"),
        fm.choice(
            &MS::driver, "driver", {"sim", "replay", "plugin"},
            "the master arm's driver plugin (docs/drivers.md): sim: the scenario through the constrained "
            "IK; replay: a CSV; plugin: the one driver_plugin names"),
        file("replay_file", false, "replay driver: CSV t_ns,seq,q1..qN (required with driver: replay)"),
        fm.file(&MS::constraints_file, "constraints", true,
                "master IK / constraints file (config/master/wam_constraints.yaml)"),
        fm.number(&MS::status_rate_hz, "status_rate_hz", "Hz", atLeast(0.1), atMost(1000),
                  "Status publish rate"),
        fm.number(&MS::max_clock_skew, "max_clock_skew_s", "s", atLeast(0), atMost(1),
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
        fp.number(&MP::master_timeout, "master_timeout_s", "s", atLeast(1e-3), atMost(10),
                  "no master sample for this long: stop commanding"),
        fp.text(&MP::slave_name, "slave_name", "the slave station whose Status triggers re-anchoring"),
        fp.number(&MP::status_rate_hz, "status_rate_hz", "Hz", atLeast(0.1), atMost(1000),
                  "Status publish rate"),
        fp.boolean(&MP::cycle_on_reception, "cycle_on_reception",
                   "map a master sample on the DDS thread that delivered it; false: on the loop thread"),
        fp.number(&MP::max_sample_age, "max_sample_age_s", "s", atLeast(1e-3), atMost(10),
                  "master and slave samples whose source is older than this are stale"),
        fp.number(&MP::max_clock_skew, "max_clock_skew_s", "s", atLeast(0), atMost(10),
                  "samples stamped later than now + this are future-dated"),
        fp.number(&MP::slave_state_max_age, "slave_state_max_age_s", "s", atLeast(1e-3), atMost(10),
                  "anchor only on a slave JointState that arrived this recently"),
        fp.number(&MP::master_jump_burst, "master_jump_burst_s", "s", atLeast(0), atMost(1),
                  "master samples may arrive bunched over this much time: the jump budget's burst (+1 mrad)"),
        fp.number(&MP::master_jump_factor, "master_jump_factor", "", atLeast(1), atMost(100),
                  "master joints may travel at most velocity_max * this per second of arrival time (plus one "
                  "burst)"),
        section("realtime", false, "real-time settings of the process")}},
      // Safety bounds (docs/safety.md): each range is what a real cell could need, so that no
      // deployment file can switch a bound off (issue 20); the station warns at start for a bound
      // set more than kLooseBoundFactor times looser than its default (slave_station/bound_warnings.cpp).
      {f,
       "slave_station",
       "teleop-slave: IK, safety limits, driver (docs/safety.md)",
       {fs.number(&SS::rate_hz, "rate_hz", "Hz", atLeast(1), atMost(10000),
                  "control and JointState publish rate"),
        section("ik", false, "the slave IK"),
        fs.number(&SS::command_timeout, "command_timeout_s", "s", atLeast(1e-3), atMost(2),
                  "no valid command for this long (monotonic): hold still"),
        fs.number(&SS::max_command_age, "max_command_age_s", "s", atLeast(1e-3), atMost(2),
                  "commands whose master sample is older are stale"),
        fs.number(&SS::max_resume_jump_m, "max_resume_jump_m", "m", atLeast(0), atMost(0.05),
                  "after a hold, a target farther than this from the EE is refused"),
        fs.choice(
            &SS::driver, "driver", {"sim", "kinematic", "plugin"},
            "the arm's driver plugin (docs/drivers.md): sim: hydraulic-like lag; kinematic: no lag (the "
            "seed's simulation); plugin: the one driver_plugin names"),
        fs.number(&SS::time_constant_s, "time_constant_s", "s", atLeast(0), atMost(10),
                  "sim: first-order lag of each joint"),
        fs.number(&SS::status_rate_hz, "status_rate_hz", "Hz", atLeast(0.1), atMost(1000),
                  "Status publish rate"),
        fs.boolean(
            &SS::cycle_on_reception, "cycle_on_reception",
            "run a command's cycle (IK, driver) on the DDS thread that delivered it; false: on the loop "
            "thread"),
        fs.number(&SS::max_cycle_rate_hz, "max_cycle_rate_hz", "Hz", atLeast(1), atMost(10000),
                  "ceiling of the control rate, >= rate_hz, on average: faster commands are coalesced"),
        fs.integer(&SS::max_cycle_burst, "max_cycle_burst", atLeast(1), atMost(100),
                   "cycles the ceiling lets run back to back (bunched commands each get one)"),
        fs.number(&SS::max_clock_skew, "max_clock_skew_s", "s", atLeast(0), atMost(1),
                  "commands stamped later than now + this are future-dated"),
        fs.number(&SS::max_resume_angle_rad, "max_resume_angle_rad", "rad", atLeast(0), atMost(0.5),
                  "after a hold, a target rotated more than this from the EE is refused"),
        fs.number(
            &SS::max_ee_speed_m_s, "max_ee_speed_m_s", "m/s", atLeast(1e-3), atMost(1),
            "commanded EE linear speed bound (token bucket over monotonic time, never refilled by a resume)"),
        fs.number(&SS::max_ee_angular_speed_rad_s, "max_ee_angular_speed_rad_s", "rad/s", atLeast(1e-3),
                  atMost(3), "commanded EE angular speed bound"),
        fs.number(&SS::ee_burst, "ee_burst_s", "s", atLeast(0), atMost(0.5),
                  "the target may run ahead of the speed bounds by this much time"),
        fs.number(&SS::max_tracking_error_m, "max_tracking_error_m", "m", atLeast(1e-4), atMost(0.25),
                  "target farther than this from the set-point EE: hold"),
        fs.numbers(&SS::workspace_min_m, "workspace_min_m", "m", atLeast(-kMaxWorkspaceM),
                   atMost(kMaxWorkspaceM),
                   "target box, slave base frame: lower corner (below workspace_max_m)"),
        fs.numbers(&SS::workspace_max_m, "workspace_max_m", "m", atLeast(-kMaxWorkspaceM),
                   atMost(kMaxWorkspaceM), "target box, slave base frame: upper corner"),
        fs.number(&SS::max_joint_divergence_rad, "max_joint_divergence_rad", "rad", atLeast(1e-3),
                  atMost(0.5),
                  "a measured joint this far from its set-point for divergence_fault_s latches a fault "
                  "(STATION_FAULT, joint_divergence; cleared by RESET)"),
        fs.number(&SS::divergence_fault_time, "divergence_fault_s", "s", atLeast(0.01), atMost(2),
                  "how long the divergence must last"),
        fs.integer(&SS::breach_fault_count, "breach_fault_count", atLeast(1),
                   atMost(slave::kMaxBreachFaultCount),
                   "this many refused-unsafe commands (too fast, outside workspace, tracking error) within "
                   "breach_fault_window_s latch a fault (repeated_breaches; cleared by RESET)"),
        fs.number(&SS::breach_fault_window, "breach_fault_window_s", "s", atLeast(0.1), atMost(600),
                  "the window of breach_fault_count"),
        numbers("sim_start_deg", 0, "-", "deg", atLeast(-720), atMost(720),
                "test use, sim and kinematic drivers: the simulated arm's start joints, one per slave joint, "
                "within "
                "its limits (default: the robot file's initial_deg); the set-point starts there too"),
        fs.integer(&SS::sim_jam_joint, "sim_jam_joint", atLeast(0), atMost(kin::kMaxJoints),
                   "test use, sim and kinematic drivers: joint q1..qN that freezes (a stuck valve) "
                   "sim_jam_after_s after "
                   "the arm first moves; 0: none"),
        fs.number(&SS::sim_jam_after_s, "sim_jam_after_s", "s", atLeast(0), atMost(3600),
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
       {fr.boolean(&RM::enabled, "enabled",
                   "the deployment allows teleop-ros2-mirror (it refuses to start otherwise)"),
        fr.integer(&RM::domain_id, "domain_id", atLeast(0), atMost(transport::kMaxDomainId),
                   "the mirror's DDS domain (ROS_DOMAIN_ID of the ROS 2 tools); not transport.domain_id"),
        fr.number(&RM::rate_hz, "rate_hz", "Hz", atLeast(1), atMost(200),
                  "republish rate: the newest sample of each stream per period"),
        text("namespace", RM{}.ros_namespace,
             "ROS 2 namespace of the topics, rt/<namespace>/... (a leading / is allowed; / alone: none); tf, "
             "tf_static and diagnostics are global"),
        fr.numbers(&RM::master_base_offset_m, "master_base_offset_m", "m", atLeast(-kMaxWorkspaceM),
                   atMost(kMaxWorkspaceM),
                   "display only: the master base in the TF frame 'world' (the slave base); rotated by the "
                   "index rotation")}},
      {f,
       "force_feedback",
       "bilateral teleoperation (docs/bilateral.md): the slave publishes its EE contact wrench, the mapper "
       "maps it to the master's frame, the master station displays it within these bounds",
       {ff.boolean(&FF::enabled, "enabled", "force feedback on (all three stations read it)"),
        ff.number(&FF::force_scale, "force_scale", "N/N", atLeast(0), atMost(10),
                  "operator force per slave force, after the index rotation (the mapper)"),
        ff.number(&FF::max_force, "max_force_n", "N", atLeast(0.1), atMost(100),
                  "largest force norm at the operator's hand (the master station)"),
        ff.number(&FF::max_rate, "max_force_rate_n_s", "N/s", atLeast(1), atMost(100000),
                  "largest change of that force per second"),
        ff.number(&FF::max_age, "max_age_s", "s", atLeast(1e-3), atMost(1),
                  "a force whose slave measurement is older than this is not displayed (zero force)"),
        ff.number(&FF::max_skew, "max_clock_skew_s", "s", atLeast(0), atMost(1),
                  "a force stamped later than now + this is not displayed (zero force)"),
        ff.boolean(&FF::passivity, "passivity",
                   "time-domain passivity control on both ends of the channel; false: observers only"),
        ff.number(&FF::max_damping, "passivity_max_damping_n_s_m", "N s/m", atLeast(0), atMost(100000),
                  "the master's controller: largest damping it adds (slave units)"),
        ff.number(&FF::max_admittance, "passivity_max_admittance_m_n_s", "m/(N s)", atLeast(0), atMost(1),
                  "the slave's controller: largest admittance it adds (the slave yields along its contact force)"),
        ff.number(&FF::drift_gain, "passivity_drift_gain_1_s", "1/s", atLeast(0), atMost(100),
                  "the slave takes its yield back at this rate when the channel's energy allows (drift "
                  "compensation); 0: never"),
        ff.number(&FF::device_mass, "sim_device_mass_kg", "kg", atLeast(0.01), atMost(100),
                  "sim master driver: the device's moving mass per Cartesian axis"),
        ff.number(&FF::device_damping, "sim_device_damping_n_s_m", "N s/m", atLeast(0), atMost(1000),
                  "sim master driver: the device's friction"),
        ff.number(&FF::hand_stiffness, "sim_hand_stiffness_n_m", "N/m", atLeast(0), atMost(100000),
                  "sim master driver: the modelled hand's grip, pulling toward the scenario's path"),
        ff.number(&FF::hand_damping, "sim_hand_damping_n_s_m", "N s/m", atLeast(0), atMost(1000),
                  "sim master driver: the modelled hand's damping")}},
      {f, "slave_station.driver_thread",
       "the slave driver's own thread: it reads the arm and writes the station's newest set-point every "
       "period, decoupled from the station's loop and DDS (docs/drivers.md)",
       driverThreadKeys()},
  };
  // Both stations drive their arm through a driver plugin: its keys follow the driver key.
  for (ParameterSection& section : sections) {
    const bool is_master = section.path == "master_station", is_slave = section.path == "slave_station";
    if (!is_master && !is_slave) continue;
    const std::vector<Parameter> keys = is_master ? driverPluginKeys(fm) : driverPluginKeys(fs);
    auto driver = std::find_if(section.parameters.begin(), section.parameters.end(),
                               [](const Parameter& p) { return p.key == "driver"; });
    section.parameters.insert(driver + 1, keys.begin(), keys.end());
  }
  return sections;
}

// ---- scenario file ---------------------------------------------------------------------------

std::vector<std::string> scenarioConstraintWords() {
  std::vector<std::string> words;
  for (const ConstraintWord& w : kScenarioConstraintWords) words.emplace_back(w.word);
  return words;
}

std::vector<ParameterSection> scenarioSections() {
  using S = ScenarioConfig;
  const Fields<S> fs;
  const std::string f = "scenario";
  return {
      {f,
       "",
       "a chapter 6 experiment or the demo (config/scenarios/)",
       {text("name", "", "scenario name"), text("description", "-", "what it shows"),
        text("seed_reference", "-", "where in the seed, e.g. \"6.1.3, Fig 6.15-6.19\""),
        fs.number(&S::time_step_s, "time_step_s", "s", atLeast(1e-4), atMost(1),
                  "the master's step (the seed's 10 ms)"),
        fs.number(&S::start_delay_s, "start_delay_s", "s", atLeast(0), atMost(60),
                  "hold before the motion starts"),
        fs.number(&S::settle_s, "settle_s", "s", atLeast(0), atMost(60), "hold after the motion ends"),
        structured("trajectory", T::kList, true, "1 to 100 straight segments of the master EE"),
        choice("constraint", "", scenarioConstraintWords(),
               "the constraint that resolves the master's redundancy"),
        choice("master_law", "-", wordsOf(ik::kMasterIkLawWords),
               "master IK law (default: the constraints file's)"),
        section("slave_ik", false, "overrides of the deployment's slave_station.ik keys"),
        choice("slave_driver", "-", {"sim", "kinematic"},
               "the slave driver the experiment needs, applied over the deployment's slave_station.driver "
               "(kinematic: the seed's simulation without servo lag); default: the deployment's"),
        numbers("master_initial_deg", 7, "-", "deg", std::nullopt, std::nullopt,
                "the master's start configuration (default: the robot file's initial_deg)"),
        numbers("slave_start_deg", 6, "-", "deg", std::nullopt, std::nullopt,
                "the simulated slave's start joints, applied over the deployment's slave_station.sim_start_deg "
                "(sim and kinematic drivers; default: the deployment's, else the robot file's initial_deg)"),
        structured("contact", T::kList, false,
                   "walls the simulated slave's EE can touch, slave base frame (sim and kinematic drivers; at most 8); "
                   "absent: free space")}},
      {f,
       "contact[]",
       "one wall: a half-space in the slave base frame, a spring and damper in parallel (docs/bilateral.md)",
       {numbers("point_m", 3, "[0, 0, 0]", "m", atLeast(-kMaxWorkspaceM), atMost(kMaxWorkspaceM),
                "a point on the surface"),
        numbers("normal", 3, "[0, 0, 1]", "", atLeast(-1e6), atMost(1e6),
                "direction into free space (made unit; not zero)"),
        number("stiffness_n_m", bilateral::ContactPlane{}.stiffness, "N/m", atLeast(0), atMost(1e7),
               "the wall's stiffness k_e"),
        number("damping_n_s_m", bilateral::ContactPlane{}.damping, "N s/m", atLeast(0), atMost(1e5),
               "the wall's damping b_e")}},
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

void append(std::vector<Parameter>& to, const std::vector<Parameter>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

std::vector<ParameterSection> constraintSections() {
  using M = ik::MasterIkParams;
  using JL = ik::JointLimitConstraintParams;
  using OB = ik::ObstacleConstraintParams;
  using JV = ik::JointVolumeConstraintParams;
  const Fields<M> fm;
  const Fields<JL> fl;
  const Fields<OB> fo;
  const Fields<JV> fv;
  const std::string f = "constraints";
  std::vector<Parameter> joint_limit{
      fl.boolean(&JL::enabled, "enabled", "a scenario's constraint key enables exactly one"),
      fl.choice(&JL::side, "side", ik::kJointLimitSideWords, "which limit is guarded"),
  };
  for (const auto& field : ik::kJointLimitFields) joint_limit.push_back(fl.declared(field));
  std::vector<Parameter> obstacle{
      fo.boolean(&OB::enabled, "enabled", "a scenario's constraint key enables exactly one"),
      fo.numbers(&OB::centre_base, "centre_base", "m", std::nullopt, std::nullopt,
                 "c: centre of the spherical obstacle, WAM base frame"),
  };
  for (const auto& field : ik::kObstacleFields) obstacle.push_back(fo.declared(field));
  std::vector<Parameter> joint_volume{
      fv.boolean(&JV::enabled, "enabled", "a scenario's constraint key enables exactly one"),
  };
  for (const auto& field : ik::kJointVolumeFields) joint_volume.push_back(fv.declared(field));
  std::vector<Parameter> top_level{
      fm.choice(&M::law, "law", ik::kMasterIkLawWords, "transpose: eq 4.31, the seed's; dls: eq 4.11 on J_e"),
      fm.choice(&M::activation, "activation", ik::kConstraintActivationWords, "how constraint rows are switched in")};
  for (const auto& field : ik::kMasterIkFields) top_level.push_back(fm.declared(field));
  append(top_level, {section("joint_limit", false, "joint-limit avoidance (4.3.2, eqs 4.22-4.24)"),
                     section("obstacle", false, "obstacle avoidance (4.3.3, eqs 4.25-4.28)"),
                     section("joint_volume", false, "joint volume limitation constraint (4.3.4)")});
  return {
      {f,
       "",
       "the master's constrained closed-loop IK (config/master/, docs/ik_master.md)",
       top_level},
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
