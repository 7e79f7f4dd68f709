// teleop-hostile: a foreign DDS participant that attacks a running teleoperation system with
// the samples of issue 9 (far and rotated targets, floods, scale extremes, e-stop storms, forged
// status, a second master, sequence/time lockout, future time stamps, a writer restart). It uses
// Fast DDS directly with the project's IDL types, QoS profiles and topic names, so none of the
// project's own sending-side checks apply. For tests (tests/hostile/) and reviews only.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>

#include "attacks.hpp"
#include "hostile_participant.hpp"
#include "teleop/config/deployment_config.hpp"
#include "teleop/config/robot_config.hpp"
#include "teleop/process/command_line.hpp"
#include "teleop/process/transport_config_reader.hpp"

namespace {

using teleop::hostile::AttackOptions;

Eigen::Vector3d parseVector(const std::string& text) {
  Eigen::Vector3d v;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v.x(), &v.y(), &v.z(), &extra) != 3) {
    throw CLI::ValidationError("--direction", "'" + text + "': expected x,y,z");
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "teleop-hostile: joins a running system's DDS domain as a foreign participant (raw Fast DDS writers, "
      "the project's types, QoS profiles and topics) and runs one attack of issue 9. Prints JSON lines: its "
      "writers' GUIDs and the times of what it did."};
  app.require_subcommand(1);
  std::string deployment_file = std::string(TELEOP_SOURCE_DIR) + "/config/deployments/local.yaml";
  teleop::process::TransportOverrides overrides;
  AttackOptions o;
  std::string direction_text;
  teleop::process::addFileOption(app, "--config", deployment_file, "deployment file of the system attacked");
  teleop::process::addTransportOptions(app, overrides);
  app.add_option("--wait-readers", o.wait_readers_s, "seconds to wait for the system's readers to match")
      ->capture_default_str();
  std::string identity;
  app.add_option(
      "--identity", identity,
      "join with the credentials of this identity of a secured deployment's PKI (e.g. mapper, console): a "
      "wrong peer that holds valid credentials; without it the attacker holds none (an open deployment)");

  std::map<std::string, double> default_duration_s;  // per attack, applied after parsing
  auto stream_options = [&](CLI::App* sub, double duration_s) {
    default_duration_s[sub->get_name()] = duration_s;
    sub->add_option("--duration", o.duration_s,
                    "seconds of the attack stream (default " + std::to_string(duration_s) + ")");
    sub->add_option("--rate", o.rate_hz, "samples per second")->check(CLI::Range(0.1, 1e5));
    sub->add_option("--seq-start", o.seq_start, "first sequence number");
  };
  auto offset_options = [&](CLI::App* sub, double distance_m) {
    sub->add_option("--distance", o.distance_m,
                    "target offset from the slave EE [m] (default " + std::to_string(distance_m) + ")");
    sub->add_option("--direction", direction_text,
                    "offset direction x,y,z in the slave base frame (default 0,0,1)");
  };

  std::map<std::string,
           std::function<int(teleop::hostile::HostileParticipant&, const teleop::config::RobotConfig&)>>
      runs;
  const teleop::config::RobotConfig* slave_robot = nullptr;  // set once the deployment is read
  auto add = [&](const std::string& name, const std::string& help) { return app.add_subcommand(name, help); };

  CLI::App* far =
      add("far-target", "engaged CartesianCommands to a target 0.3 m from the slave EE (issue 9.1)");
  offset_options(far, 0.3);
  stream_options(far, 1.5);
  runs["far-target"] = [&](auto& p, auto&) { return farTarget(p, o); };

  CLI::App* rotated =
      add("rotated-target", "targets at the slave's own position, rotated 150 deg about an axis (9.1)");
  rotated->add_option("--angle", o.angle_deg, "rotation [deg]")->capture_default_str();
  rotated->add_option("--direction", direction_text, "rotation axis x,y,z, slave base frame (default 0,0,1)");
  stream_options(rotated, 1.5);
  runs["rotated-target"] = [&](auto& p, auto&) { return rotatedTarget(p, o); };

  CLI::App* flood =
      add("flood", "1e5 commands as fast as possible, each a little ahead of the slave's live EE (9.2)");
  flood->add_option("--count", o.count, "commands")->capture_default_str();
  flood->add_option("--lead", o.lead_m, "target ahead of the slave EE [m]")->capture_default_str();
  flood->add_option("--direction", direction_text, "lead direction x,y,z (default 0,0,1)");
  flood->add_option("--seq-start", o.seq_start, "first sequence number");
  runs["flood"] = [&](auto& p, auto&) { return commandFlood(p, o); };

  CLI::App* scale = add("scale-extremes", "SET_SCALE 1e9, 1e300, 0, -1, NaN to every station (9.3)");
  scale->add_option("--values", o.scales, "the scales sent, in order");
  scale->add_option("--interval", o.interval_s, "seconds between two values")->capture_default_str();
  runs["scale-extremes"] = [&](auto& p, auto&) { return scaleExtremes(p, o); };

  CLI::App* estop =
      add("estop-storm",
          "ESTOP, then at once: 30 commands to another station (other-station), 500 SET_SCALE (scale) "
          "or 1000 ENGAGE (engage) (9.4)");
  estop->add_option("--storm", o.storm, "other-station | scale | engage")
      ->check(CLI::IsMember({"other-station", "scale", "engage"}))
      ->capture_default_str();
  runs["estop-storm"] = [&](auto& p, auto&) { return estopStorm(p, o); };

  CLI::App* forged =
      add("forged-status", "StationStatus 'holding' in the name of a station, from a second writer (9.6)");
  forged->add_option("--station", o.station, "station impersonated")->capture_default_str();
  forged->add_option("--count", o.count, "reports (default 20)");
  forged->add_option("--rate", o.rate_hz, "reports per second (default 10)");
  runs["forged-status"] = [&](auto& p, auto&) { return forgedStatus(p, o); };

  CLI::App* second = add("second-master",
                         "a master JointState stream at another pose, interleaving with the real one (9.8)");
  second->add_option("--offset", o.offset_deg, "added to the master's joint 1 [deg]")->capture_default_str();
  stream_options(second, 2.0);
  runs["second-master"] = [&](auto& p, auto& master) { return secondMaster(p, o, master); };

  CLI::App* lock = add("lockout", "one sample with seq 2^64-1 and publish time INT64_MAX (9.8)");
  lock->add_option("--topic", o.lockout_topic, "command (slave's input) | master (mapper's input)")
      ->check(CLI::IsMember({"command", "master"}))
      ->capture_default_str();
  runs["lockout"] = [&](auto& p, auto& master) { return lockout(p, o, master); };

  CLI::App* future = add("future", "commands dated 1 h in the future, 4 mm from the slave EE (9.8)");
  future->add_option("--ahead", o.future_s, "how far in the future [s]")->capture_default_str();
  offset_options(future, 0.004);
  stream_options(future, 1.0);
  runs["future"] = [&](auto& p, auto&) { return futureTimestamps(p, o); };

  CLI::App* restart = add(
      "writer-restart",
      "0.5 s of commands at the slave EE, then a new writer (new GUID, seq from the start) 0.1 m away (9.8)");
  offset_options(restart, 0.1);
  stream_options(restart, 1.0);
  runs["writer-restart"] = [&](auto& p, auto&) { return writerRestart(p, o); };

  CLI::App* nan = add("nan-target", "engaged commands whose target position is NaN");
  stream_options(nan, 0.2);
  runs["nan-target"] = [&](auto& p, auto&) { return nanTarget(p, o); };

  // A wrong peer with valid credentials (issue 20, item 8): run with --identity mapper (or
  // console) on a secured deployment.
  CLI::App* alt = add(
      "alternate", "targets alternating +-1.25 mm about the slave EE, every sample (unbounded acceleration)");
  alt->add_option("--amplitude", o.amplitude_m, "[m]")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  alt->add_option("--direction", direction_text, "axis x,y,z, slave base frame (default 0,0,1)");
  stream_options(alt, 1.0);
  runs["alternate"] = [&](auto& p, auto&) { return alternate(p, o); };

  CLI::App* hold =
      add("hold-resume",
          "repeats resume (+4.5 mm from the EE), burst (+24.75 mm), breach (+1 m: the slave holds): "
          "each resume once refilled the speed allowance");
  hold->add_option("--resume", o.resume_m, "[m]")->capture_default_str();
  hold->add_option("--burst", o.burst_m, "[m]")->capture_default_str();
  hold->add_option("--breach", o.breach_m, "[m]")->capture_default_str();
  hold->add_option("--direction", direction_text, "direction x,y,z, slave base frame (default 0,0,1)");
  stream_options(hold, 1.0);
  runs["hold-resume"] = [&](auto& p, auto&) { return holdResume(p, o); };

  CLI::App* dr = add("drift", "a target drifting away from the EE at 0.2 m/s, each step inside every bound");
  dr->add_option("--speed", o.speed_m_s, "[m/s]")->capture_default_str()->check(CLI::Range(0.0, 10.0));
  dr->add_option("--direction", direction_text, "direction x,y,z, slave base frame (default 0,0,1)");
  stream_options(dr, 5.0);
  runs["drift"] = [&](auto& p, auto&) { return drift(p, o); };

  CLI::App* rep =
      add("replay", "the commands of a recording (cartesian_command.csv), as recorded or stamped now");
  teleop::process::addFileOption(*rep, "--file", o.replay_file, "a recording's cartesian_command.csv")
      ->required();
  rep->add_flag("--restamp", o.restamp, "stamp each sample now (default: its recorded stamps)");
  rep->add_option("--seq-start", o.seq_start, "first sequence number");
  runs["replay"] = [&](auto& p, auto&) { return replay(p, o); };

  CLI::App* fake =
      add("fake-slave",
          "another slave-role identity posing as the slave: its joint states 20 deg away on joint 1, "
          "Status 'holding' named slave (run with --identity of a second slave of the PKI)");
  fake->add_option("--offset", o.offset_deg, "added to joint 1 of the robot file's initial pose [deg]")
      ->capture_default_str();
  stream_options(fake, 3.0);
  runs["fake-slave"] = [&](auto& p, auto&) {
    return fakeSlave(p, o, *slave_robot, identity.empty() ? "slave" : identity);
  };

  CLI::App* ff = add("forged-force",
                     "force feedback's streams from a second writer: a 100 N force on master/force (for the "
                     "operator's hand) and slave/wrench (the slave's contact), freshly stamped");
  ff->add_option("--force", o.force_n, "[N]")->capture_default_str()->check(CLI::Range(0.0, 1e6));
  ff->add_option("--direction", direction_text, "direction x,y,z (default 0,0,1)");
  ff->add_option("--stream", o.force_stream, "master, slave or both")
      ->capture_default_str()
      ->check(CLI::IsMember({"master", "slave", "both"}));
  stream_options(ff, 2.0);
  runs["forged-force"] = [&](auto& p, auto&) { return forgedForce(p, o); };

  add("engage-and-vanish", "an ENGAGE to every station, then SIGKILL to itself (a console gone mid-engage)");
  runs["engage-and-vanish"] = [&](auto& p, auto&) { return engageAndVanish(p, o); };

  if (const std::optional<int> exit_code = teleop::process::parseCommandLine(app, argc, argv))
    return *exit_code;
  // Per-attack defaults that differ from the shared options' defaults.
  CLI::App* chosen = app.get_subcommands().front();
  const std::string attack = chosen->get_name();
  if (default_duration_s.count(attack) && chosen->count("--duration") == 0)
    o.duration_s = default_duration_s[attack];
  if (attack == "forged-status") {
    if (forged->count("--count") == 0) o.count = 20;
    if (forged->count("--rate") == 0) o.rate_hz = 10.0;
  }
  if ((attack == "future") && future->count("--distance") == 0) o.distance_m = 0.004;
  if ((attack == "writer-restart") && restart->count("--distance") == 0) o.distance_m = 0.1;
  try {
    if (!direction_text.empty()) o.direction = parseVector(direction_text);
    const teleop::config::DeploymentConfig deployment = teleop::config::loadDeployment(deployment_file);
    const teleop::config::RobotConfig master = teleop::config::loadRobotConfig(deployment.master_robot_file);
    const teleop::config::RobotConfig slave = teleop::config::loadRobotConfig(deployment.slave_robot_file);
    slave_robot = &slave;
    // With --identity the attacker holds that identity's credentials (a station name of the PKI).
    const teleop::transport::TransportConfig transport =
        teleop::process::readTransportConfig(deployment, overrides, identity);
    teleop::hostile::HostileParticipant participant(transport, slave);
    teleop::hostile::report(
        "attack", "\"name\": \"" + attack + "\", \"domain_id\": " + std::to_string(transport.domain_id));
    return runs.at(attack)(participant, master);
  } catch (const CLI::ValidationError& e) {
    std::fprintf(stderr, "teleop-hostile: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleop-hostile: %s\n", e.what());
    return 1;
  }
}
