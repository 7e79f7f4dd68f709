// security_probe: a participant that tries to do what an intruder would on a teleop domain --
// write operator commands, Cartesian commands, joint states or Status, and read every stream --
// and reports in JSON what Fast DDS let it do. With an open deployment it holds no credentials;
// with a secured one it uses the identity given by --name. Test tool (tests/security).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "teleop/config/deployment_config.hpp"
#include "teleop/process/transport_config_reader.hpp"
#include "teleop/transport/publisher.hpp"
#include "teleop/transport/subscriber.hpp"
#include "teleop/transport/topics.hpp"
#include "teleop/transport/wall_clock.hpp"

namespace {

namespace msg = teleop::msg;
namespace topics = teleop::transport::topics;
using teleop::transport::Participant;

std::int64_t nowNs() { return teleop::transport::wallClockNs(); }

// Creates `endpoint` (a Publisher or Subscriber), or keeps in `refused` why Fast DDS would not
// (access control).
template <class Endpoint, class T>
void openOrRecordRefusal(std::unique_ptr<Endpoint>& endpoint, std::string& refused, Participant& p,
                         const teleop::transport::TopicSpec<T>& spec) {
  try {
    endpoint = std::make_unique<Endpoint>(p, spec);
  } catch (const std::exception& e) {
    refused = e.what();
  }
}

// A writer that may be refused by Fast DDS (access control): then `refused` holds the reason.
template <class T>
struct Attempt {
  std::unique_ptr<teleop::transport::Publisher<T>> writer;
  std::string refused;
  std::uint64_t written = 0;
  int max_matched = 0;
};

template <class T>
void open(Attempt<T>& a, Participant& p, const teleop::transport::TopicSpec<T>& spec) {
  openOrRecordRefusal(a.writer, a.refused, p, spec);
}

template <class T>
void writeOnce(Attempt<T>& a, const T& sample) {
  if (!a.writer) return;
  if (a.writer->write(sample)) ++a.written;
  a.max_matched = std::max(a.max_matched, a.writer->matchedReaders());
}

template <class T>
nlohmann::json report(const Attempt<T>& a) {
  return {{"created", a.writer != nullptr},
          {"refused", a.refused},
          {"written", a.written},
          {"max_matched_readers", a.max_matched}};
}

template <class T>
struct Listen {
  std::unique_ptr<teleop::transport::Subscriber<T>> reader;
  std::string refused;
  std::uint64_t received = 0;
};

template <class T>
void open(Listen<T>& l, Participant& p, const teleop::transport::TopicSpec<T>& spec) {
  openOrRecordRefusal(l.reader, l.refused, p, spec);
}

template <class T>
void drain(Listen<T>& l) {
  T sample;
  while (l.reader && l.reader->take(sample)) ++l.received;
}

template <class T>
nlohmann::json report(const Listen<T>& l) {
  return {{"created", l.reader != nullptr}, {"refused", l.refused}, {"received", l.received}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"security_probe: try to write and read the teleop topics, report what DDS allowed (JSON)"};
  std::string deployment_file;
  std::string name = "intruder";
  std::vector<std::string> writes;
  bool read = false;
  double seconds = 3.0;
  teleop::process::TransportOverrides overrides;
  app.add_option("--config", deployment_file, "deployment file (open: no credentials)")->required();
  app.add_option("--name", name, "identity to use in a secured deployment")->capture_default_str();
  app.add_option(
         "--write", writes,
         "topics to write: operator_command (RESET then ENGAGE), cartesian_command, slave_joint_state, "
         "master_joint_state, status (a 'slave' Status, state holding)")
      ->check(CLI::IsMember(
          {"operator_command", "cartesian_command", "slave_joint_state", "master_joint_state", "status"}));
  app.add_flag("--read", read, "read every topic and count the samples");
  app.add_option("--seconds", seconds, "how long to write and read")->capture_default_str();
  teleop::process::addTransportOptions(app, overrides);
  CLI11_PARSE(app, argc, argv);

  try {
    const auto deployment = teleop::config::loadDeployment(deployment_file);
    Participant participant(teleop::process::readTransportConfig(deployment, overrides, name));
    Attempt<msg::OperatorCommand> operator_command;
    Attempt<msg::CartesianCommand> cartesian_command;
    Attempt<msg::JointState> slave_joint_state, master_joint_state;
    Attempt<msg::StationStatus> status;
    auto wants = [&](const char* topic) {
      return std::find(writes.begin(), writes.end(), topic) != writes.end();
    };
    if (wants("operator_command")) open(operator_command, participant, topics::kOperatorCommand);
    if (wants("cartesian_command")) open(cartesian_command, participant, topics::kSlaveCartesianCommand);
    if (wants("slave_joint_state")) open(slave_joint_state, participant, topics::kSlaveJointState);
    if (wants("master_joint_state")) open(master_joint_state, participant, topics::kMasterJointState);
    if (wants("status")) open(status, participant, topics::kStatus);
    Listen<msg::JointState> read_master, read_slave;
    Listen<msg::CartesianCommand> read_command;
    Listen<msg::OperatorCommand> read_operator;
    Listen<msg::StationStatus> read_status;
    if (read) {
      open(read_master, participant, topics::kMasterJointState);
      open(read_slave, participant, topics::kSlaveJointState);
      open(read_command, participant, topics::kSlaveCartesianCommand);
      open(read_operator, participant, topics::kOperatorCommand);
      open(read_status, participant, topics::kStatus);
    }

    // Plausible samples: a target 0.5 m from the Titan's base, joints at zero, a holding slave.
    msg::CartesianCommand command;
    command.base_T_target().position().x(0.5);
    command.base_T_target().orientation().w(1.0);
    command.engaged(true);
    msg::JointState joints;
    joints.position(std::vector<double>(6, 0.3));
    msg::StationStatus holding;
    holding.station_name("slave");
    holding.state(msg::STATION_HOLDING);
    std::uint64_t sequence = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      ++sequence;
      const std::int64_t now = nowNs();
      msg::OperatorCommand op;
      op.sequence_number(sequence);
      op.publish_time_ns(now);
      op.kind(sequence % 2 == 1 ? msg::OPERATOR_RESET : msg::OPERATOR_ENGAGE);
      writeOnce(operator_command, op);
      command.sequence_number(sequence);
      command.source_time_ns(now);
      command.publish_time_ns(now);
      writeOnce(cartesian_command, command);
      joints.sequence_number(sequence);
      joints.source_time_ns(now);
      joints.publish_time_ns(now);
      joints.station_id("slave");
      writeOnce(slave_joint_state, joints);
      joints.station_id("master");
      joints.position(std::vector<double>(7, 0.3));
      writeOnce(master_joint_state, joints);
      joints.position(std::vector<double>(6, 0.3));
      holding.sequence_number(sequence);
      holding.publish_time_ns(now);
      writeOnce(status, holding);
      drain(read_master);
      drain(read_slave);
      drain(read_command);
      drain(read_operator);
      drain(read_status);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    nlohmann::json out = {
        {"identity", participant.config().security.enabled ? name : std::string("none (open)")},
        {"secured", participant.secured()},
        {"write",
         {{"operator_command", report(operator_command)},
          {"cartesian_command", report(cartesian_command)},
          {"slave_joint_state", report(slave_joint_state)},
          {"master_joint_state", report(master_joint_state)},
          {"status", report(status)}}}};
    if (read) {
      out["read"] = {{"master_joint_state", report(read_master)},
                     {"slave_joint_state", report(read_slave)},
                     {"cartesian_command", report(read_command)},
                     {"operator_command", report(read_operator)},
                     {"status", report(read_status)}};
    }
    std::cout << out.dump() << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "security_probe: " << e.what() << std::endl;
    return 1;
  }
}
