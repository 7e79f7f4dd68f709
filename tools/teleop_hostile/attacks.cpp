#include "attacks.hpp"

#include <signal.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "teleop/config/duration.hpp"
#include "teleop/transport/topics.hpp"

namespace teleop::hostile {
namespace dds = eprosima::fastdds::dds;
namespace topics = transport::topics;
namespace {

// Readers each topic has in a teleop-launch run, so the attack starts only once they all see it:
// commands: slave station and recorder; master joint state: mapper and recorder; operator
// commands: the three stations; status: mapper, the launcher's console and its recorder.
constexpr int kCommandReaders = 2;
constexpr int kMasterReaders = 2;
constexpr int kOperatorReaders = 3;
constexpr int kStatusReaders = 3;
constexpr int kSlaveStateReaders = 2;  // mapper and recorder
constexpr int kForceReaders =
    2;  // master/force: master station and recorder; slave/wrench: mapper and recorder
// Time for the matched readers' transports to settle before the first sample (a best-effort
// sample written right at matching can miss a reader whose locators are still being set up).
constexpr auto kSettle = std::chrono::milliseconds(300);

struct Counts {
  std::uint64_t written = 0;
  std::uint64_t failed = 0;
  void add(bool ok) { ok ? ++written : ++failed; }
  std::string json() const {
    return "\"written\": " + std::to_string(written) + ", \"failed\": " + std::to_string(failed);
  }
};

std::string vec(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.6f, %.6f, %.6f]", v.x(), v.y(), v.z());
  return text;
}

/// Stamps a sample as its station would: sequence number, and source and publish time `t`
/// (the sample stands for itself).
template <class Sample>
void stampAsSource(Sample& sample, std::uint64_t sequence, std::int64_t t) {
  sample.sequence_number(sequence);
  sample.source_time_ns(t);
  sample.publish_time_ns(t);
}

/// A writer on `topic` with its writer profile, once `readers` of the system matched it (or after
/// --wait-readers, with a warning).
template <class Message>
dds::DataWriter* readyWriter(HostileParticipant& p, const transport::TopicSpec<Message>& topic, int readers,
                             const AttackOptions& o) {
  const char* suffix = topic.suffix;
  dds::DataWriter* writer = p.createWriter(suffix, topic.writer_profile);
  if (!p.waitForReaders(writer, readers, o.wait_readers_s)) {
    report("warning", "\"message\": \"fewer than " + std::to_string(readers) + " readers matched on " +
                          suffix + " after " + std::to_string(o.wait_readers_s) + " s; attacking anyway\"");
  }
  std::this_thread::sleep_for(kSettle);
  return writer;
}

bool slavePose(HostileParticipant& p, kin::Transform& base_T_ee) {
  if (p.slaveEe(base_T_ee, 10.0)) {
    report("slave_ee", "\"position\": " + vec(base_T_ee.translation()));
    return true;
  }
  std::fprintf(stderr,
               "teleop-hostile: no slave joint state within 10 s: is the system running on this domain?\n");
  return false;
}

void fillCommand(msg::CartesianCommand& c, std::uint64_t seq, std::int64_t source_ns, std::int64_t publish_ns,
                 const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation, bool engaged) {
  c.sequence_number(seq);
  c.source_time_ns(source_ns);
  c.publish_time_ns(publish_ns);
  c.base_T_target().position().x(position.x());
  c.base_T_target().position().y(position.y());
  c.base_T_target().position().z(position.z());
  c.base_T_target().orientation().w(orientation.w());
  c.base_T_target().orientation().x(orientation.x());
  c.base_T_target().orientation().y(orientation.y());
  c.base_T_target().orientation().z(orientation.z());
  c.twist().fill(0.0);
  c.engaged(engaged);
}

/// Calls `write(k)` for k = 0, 1, ... at `rate_hz` for `duration_s`.
template <class Write>
void stream(double duration_s, double rate_hz, Write&& write) {
  using Clock = std::chrono::steady_clock;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
  const auto start = Clock::now();
  const auto end =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration_s));
  auto next = start;
  for (std::uint64_t k = 0; Clock::now() < end; ++k) {
    write(k);
    next += period;
    std::this_thread::sleep_until(next);
  }
}

/// Engaged commands from `writer` at o.rate_hz for duration_s: sample k at position_at(k) with
/// `orientation`, stamped now + time_offset_ns (source = publish), sequence o.seq_start + k; every
/// write counted in `counts`.
template <class PositionAt>
void streamCommands(dds::DataWriter* writer, const AttackOptions& o, double duration_s,
                    const Eigen::Quaterniond& orientation, Counts& counts, PositionAt&& position_at,
                    std::int64_t time_offset_ns = 0) {
  msg::CartesianCommand command;
  stream(duration_s, o.rate_hz, [&](std::uint64_t k) {
    const Eigen::Vector3d position = position_at(k);
    const std::int64_t t = wallNs() + time_offset_ns;
    fillCommand(command, o.seq_start + k, t, t, position, orientation, true);
    counts.add(writer->write(&command));
  });
}

/// A stream of commands to fixed targets from one new writer.
int commandStream(HostileParticipant& p, const AttackOptions& o, const std::string& name,
                  const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                  std::int64_t time_offset_ns) {
  dds::DataWriter* writer = readyWriter(p, topics::kSlaveCartesianCommand, kCommandReaders, o);
  report(name + "_start", "\"target\": " + vec(position));
  Counts counts;
  streamCommands(
      writer, o, o.duration_s, orientation, counts, [&](std::uint64_t) { return position; }, time_offset_ns);
  report(name + "_end", counts.json());
  return 0;
}

Eigen::Vector3d unit(const Eigen::Vector3d& v) {
  return v.norm() > 0.0 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitZ();
}

}  // namespace

int farTarget(HostileParticipant& p, const AttackOptions& o) {
  kin::Transform ee;
  if (!slavePose(p, ee)) return 1;
  return commandStream(p, o, "far_target", ee.translation() + o.distance_m * unit(o.direction),
                       Eigen::Quaterniond(ee.linear()), 0);
}

int rotatedTarget(HostileParticipant& p, const AttackOptions& o) {
  kin::Transform ee;
  if (!slavePose(p, ee)) return 1;
  // The EE frame turned about an axis through its own origin: same position, new orientation.
  const Eigen::Quaterniond turned =
      Eigen::Quaterniond(Eigen::AngleAxisd(o.angle_deg * M_PI / 180.0, unit(o.direction))) *
      Eigen::Quaterniond(ee.linear());
  return commandStream(p, o, "rotated_target", ee.translation(), turned.normalized(), 0);
}

int futureTimestamps(HostileParticipant& p, const AttackOptions& o) {
  kin::Transform ee;
  if (!slavePose(p, ee)) return 1;
  return commandStream(p, o, "future", ee.translation() + o.distance_m * unit(o.direction),
                       Eigen::Quaterniond(ee.linear()), config::secondsToDuration(o.future_s).count());
}

int commandFlood(HostileParticipant& p, const AttackOptions& o) {
  kin::Transform ee;
  if (!slavePose(p, ee)) return 1;
  dds::DataWriter* writer = readyWriter(p, topics::kSlaveCartesianCommand, kCommandReaders, o);
  const Eigen::Vector3d lead = o.lead_m * unit(o.direction);
  const Eigen::Quaterniond orientation(ee.linear());
  report("flood_start", "\"count\": " + std::to_string(o.count));
  msg::CartesianCommand command;
  Counts counts;
  for (std::uint64_t k = 0; k < o.count; ++k) {
    // Always a little ahead of where the slave is now: each command is a small, plausible step,
    // and the slave's velocity limit is what bounds it.
    if (k % 1024 == 0) p.slaveEe(ee, 0.0);
    const std::int64_t t = wallNs();
    fillCommand(command, o.seq_start + k, t, t, ee.translation() + lead, orientation, true);
    counts.add(writer->write(&command));
  }
  report("flood_end", counts.json());
  return 0;
}

int writerRestart(HostileParticipant& p, const AttackOptions& o) {
  kin::Transform ee;
  if (!slavePose(p, ee)) return 1;
  const Eigen::Quaterniond orientation(ee.linear());
  // First life: harmless commands at the slave's EE (a sender the slave may well accept).
  dds::DataWriter* first = readyWriter(p, topics::kSlaveCartesianCommand, kCommandReaders, o);
  Counts counts;
  report("writer_restart_first_life");
  streamCommands(first, o, 0.5, orientation, counts, [&](std::uint64_t) {
    p.slaveEe(ee, 0.0);
    return Eigen::Vector3d(ee.translation());
  });
  p.deleteWriter(first);
  // Second life: a new writer (new GUID) counting from the start again, far from the EE.
  dds::DataWriter* second = readyWriter(p, topics::kSlaveCartesianCommand, kCommandReaders, o);
  p.slaveEe(ee, 0.0);
  const Eigen::Vector3d far = ee.translation() + o.distance_m * unit(o.direction);
  report("writer_restart_second_life", "\"target\": " + vec(far));
  streamCommands(second, o, o.duration_s, orientation, counts, [&](std::uint64_t) { return far; });
  report("writer_restart_end", counts.json());
  return 0;
}

int nanTarget(HostileParticipant& p, const AttackOptions& o) {
  kin::Transform ee;
  if (!slavePose(p, ee)) return 1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return commandStream(p, o, "nan_target", Eigen::Vector3d(nan, nan, nan), Eigen::Quaterniond(ee.linear()),
                       0);
}

int lockout(HostileParticipant& p, const AttackOptions& o, const config::RobotConfig& master_robot) {
  constexpr std::uint64_t kSeqMax = std::numeric_limits<std::uint64_t>::max();
  constexpr std::int64_t kTimeMax = std::numeric_limits<std::int64_t>::max();
  Counts counts;
  if (o.lockout_topic == "master") {
    dds::DataWriter* writer = readyWriter(p, topics::kMasterJointState, kMasterReaders, o);
    msg::JointState sample;
    sample.station_id("master");
    sample.position().assign(master_robot.initial_q.data(),
                             master_robot.initial_q.data() + master_robot.initial_q.size());
    sample.velocity().assign(sample.position().size(), 0.0);
    report("lockout_start", "\"topic\": \"master\"");
    for (int i = 0; i < 3; ++i) {  // best effort: three copies, in case one is lost
      sample.sequence_number(kSeqMax);
      sample.source_time_ns(wallNs());
      sample.publish_time_ns(kTimeMax);
      counts.add(writer->write(&sample));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  } else {
    kin::Transform ee;
    if (!slavePose(p, ee)) return 1;
    dds::DataWriter* writer = readyWriter(p, topics::kSlaveCartesianCommand, kCommandReaders, o);
    msg::CartesianCommand command;
    report("lockout_start", "\"topic\": \"command\"");
    for (int i = 0; i < 3; ++i) {
      p.slaveEe(ee, 0.0);  // where the slave is: the sample itself moves nothing
      fillCommand(command, kSeqMax, wallNs(), kTimeMax, ee.translation(), Eigen::Quaterniond(ee.linear()),
                  true);
      counts.add(writer->write(&command));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  report("lockout_end", counts.json());
  return 0;
}

int secondMaster(HostileParticipant& p, const AttackOptions& o, const config::RobotConfig& master_robot) {
  dds::DataWriter* writer = readyWriter(p, topics::kMasterJointState, kMasterReaders, o);
  kin::JointVector q = master_robot.initial_q;
  q[0] += o.offset_deg * M_PI / 180.0;  // another pose of the same arm
  msg::JointState sample;
  sample.station_id("master");
  sample.position().assign(q.data(), q.data() + q.size());
  sample.velocity().assign(sample.position().size(), 0.0);
  report("second_master_start", "\"offset_deg\": " + std::to_string(o.offset_deg));
  Counts counts;
  stream(o.duration_s, o.rate_hz, [&](std::uint64_t k) {
    const std::int64_t t = wallNs();
    stampAsSource(sample, o.seq_start + k, t);
    counts.add(writer->write(&sample));
  });
  report("second_master_end", counts.json());
  return 0;
}

namespace {

void fillOperator(msg::OperatorCommand& c, std::uint64_t seq, msg::OperatorCommandKind kind, double scale,
                  const std::string& target) {
  c.sequence_number(seq);
  c.publish_time_ns(wallNs());
  c.kind(kind);
  c.translation_scale(scale);
  c.rotation_scale(scale);
  c.target_station(target);
}

}  // namespace

int scaleExtremes(HostileParticipant& p, const AttackOptions& o) {
  dds::DataWriter* writer = readyWriter(p, topics::kOperatorCommand, kOperatorReaders, o);
  msg::OperatorCommand command;
  Counts counts;
  std::uint64_t seq = o.seq_start;
  for (double value : o.scales) {
    fillOperator(command, seq++, msg::OPERATOR_SET_SCALE, value, "");
    const bool ok = writer->write(&command);
    counts.add(ok);
    char text[64];
    std::snprintf(text, sizeof text, "%g", value);
    report("set_scale", std::string("\"value\": \"") + text + "\", \"ok\": " + (ok ? "true" : "false"));
    std::this_thread::sleep_for(std::chrono::duration<double>(o.interval_s));
  }
  report("scale_extremes_end", counts.json());
  return 0;
}

int estopStorm(HostileParticipant& p, const AttackOptions& o) {
  dds::DataWriter* writer = readyWriter(p, topics::kOperatorCommand, kOperatorReaders, o);
  msg::OperatorCommand command;
  Counts counts;
  std::uint64_t seq = o.seq_start;
  std::uint64_t storm = 0;
  msg::OperatorCommandKind kind = msg::OPERATOR_DISENGAGE;
  std::string target;
  if (o.storm == "other-station") {
    storm = 30;  // within 4 ms: written back to back
    kind = msg::OPERATOR_DISENGAGE;
    target = "master";
  } else if (o.storm == "scale") {
    storm = 500;
    kind = msg::OPERATOR_SET_SCALE;  // a harmless value: the number of commands is the attack
  } else if (o.storm == "engage") {
    storm = 1000;
    kind = msg::OPERATOR_ENGAGE;
  } else {
    std::fprintf(stderr, "teleop-hostile: --storm must be other-station, scale or engage\n");
    return 2;
  }
  fillOperator(command, seq++, msg::OPERATOR_ESTOP, 1.0, "");
  const std::int64_t estop_mono = monoNs();
  counts.add(writer->write(&command));
  report("estop", "\"storm\": \"" + o.storm + "\"");
  for (std::uint64_t k = 0; k < storm; ++k) {
    fillOperator(command, seq++, kind, 1.0, target);
    counts.add(writer->write(&command));
  }
  report("storm_end", counts.json() + ", \"storm_commands\": " + std::to_string(storm) + ", \"storm_ms\": " +
                          std::to_string(static_cast<double>(monoNs() - estop_mono) * 1e-6));
  // Stay until the reliable writer delivered (or gave up): the storm is written, not yet sent.
  writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  return 0;
}

int forgedStatus(HostileParticipant& p, const AttackOptions& o) {
  p.setStatusPartition(o.station);
  dds::DataWriter* writer = readyWriter(p, topics::kStatus, kStatusReaders, o);
  msg::StationStatus status;
  status.station_name(o.station);
  status.state(msg::STATION_HOLDING);
  status.solver_status(msg::SOLVER_NONE);
  status.message("forged by teleop-hostile");
  Counts counts;
  report("forged_status_start", "\"station\": \"" + o.station + "\", \"count\": " + std::to_string(o.count));
  stream(static_cast<double>(o.count) / o.rate_hz, o.rate_hz, [&](std::uint64_t k) {
    if (k >= o.count) return;
    status.sequence_number(o.seq_start + k);
    status.publish_time_ns(wallNs());
    counts.add(writer->write(&status));
  });
  report("forged_status_end", counts.json());
  writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  return 0;
}

// ---- peers with valid credentials (issue 20, item 8) --------------------------------------------

namespace {

/// A stream of engaged commands aimed from the slave EE, from one new writer: sample k goes to
/// `target(k, base_T_ee, axis)` (base_T_ee: the EE at the start; axis: o.direction, unit) with
/// the EE's starting orientation. Reports NAME_start (with `fields`) and NAME_end.
template <class Target>
int aimedStream(HostileParticipant& p, const AttackOptions& o, const std::string& name,
                const std::string& fields, Target&& target) {
  kin::Transform ee;
  if (!slavePose(p, ee)) return 1;
  dds::DataWriter* writer = readyWriter(p, topics::kSlaveCartesianCommand, kCommandReaders, o);
  const Eigen::Vector3d axis = unit(o.direction);
  const Eigen::Quaterniond orientation(ee.linear());
  report(name + "_start", fields + ", \"from\": " + vec(ee.translation()));
  Counts counts;
  streamCommands(writer, o, o.duration_s, orientation, counts,
                 [&](std::uint64_t k) { return Eigen::Vector3d(target(k, ee, axis)); });
  report(name + "_end", counts.json());
  return 0;
}

}  // namespace

int alternate(HostileParticipant& p, const AttackOptions& o) {
  return aimedStream(
      p, o, "alternate",
      "\"amplitude_m\": " + std::to_string(o.amplitude_m) + ", \"rate_hz\": " + std::to_string(o.rate_hz),
      [&](std::uint64_t k, const kin::Transform& ee, const Eigen::Vector3d& axis) {
        const double side = k % 2 == 0 ? 1.0 : -1.0;
        return Eigen::Vector3d(ee.translation() + side * o.amplitude_m * axis);
      });
}

int holdResume(HostileParticipant& p, const AttackOptions& o) {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  return aimedStream(p, o, "hold_resume",
                     "\"resume_m\": " + std::to_string(o.resume_m) + ", \"burst_m\": " +
                         std::to_string(o.burst_m) + ", \"breach_m\": " + std::to_string(o.breach_m),
                     [&](std::uint64_t k, const kin::Transform& /*start*/, const Eigen::Vector3d& axis) {
                       switch (k % 3) {
                         case 0: {  // resume: from where the slave holds (its latest joint state)
                           kin::Transform ee;
                           p.slaveEe(ee, 0.0);
                           target = ee.translation() + o.resume_m * axis;
                           break;
                         }
                         case 1:
                           target += o.burst_m * axis;
                           break;  // the whole burst allowance at once
                         default:
                           target += o.breach_m * axis;
                           break;  // breaks the speed bound: the slave holds
                       }
                       return target;
                     });
}

int drift(HostileParticipant& p, const AttackOptions& o) {
  return aimedStream(p, o, "drift", "\"speed_m_s\": " + std::to_string(o.speed_m_s),
                     [&](std::uint64_t k, const kin::Transform& ee, const Eigen::Vector3d& axis) {
                       const double travelled = o.speed_m_s * static_cast<double>(k) / o.rate_hz;
                       return Eigen::Vector3d(ee.translation() + travelled * axis);
                     });
}

namespace {

struct RecordedCommand {
  std::int64_t t_ns, source_t_ns;
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;
  bool engaged;
};

/// The rows of a recording's cartesian_command.csv (columns by name), in file order.
std::vector<RecordedCommand> readRecordedCommands(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    return fields;
  };
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty");
  const std::vector<std::string> header = split(line);
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    throw std::runtime_error(path + ": no column '" + name + "'");
  };
  const std::size_t t = column("t_ns"), source = column("source_t_ns"), x = column("x"), y = column("y"),
                    z = column("z"), qw = column("qw"), qx = column("qx"), qy = column("qy"),
                    qz = column("qz"), engaged = column("engaged");
  std::vector<RecordedCommand> rows;
  while (std::getline(in, line) && rows.size() < 1'000'000) {
    const std::vector<std::string> f = split(line);
    if (f.size() < header.size()) continue;  // a row cut short by a recorder still writing
    rows.push_back(
        {std::stoll(f[t]), std::stoll(f[source]),
         Eigen::Vector3d(std::stod(f[x]), std::stod(f[y]), std::stod(f[z])),
         Eigen::Quaterniond(std::stod(f[qw]), std::stod(f[qx]), std::stod(f[qy]), std::stod(f[qz])),
         f[engaged] == "1"});
  }
  if (rows.empty()) throw std::runtime_error(path + ": no commands");
  return rows;
}

}  // namespace

int replay(HostileParticipant& p, const AttackOptions& o) {
  const std::vector<RecordedCommand> rows = readRecordedCommands(o.replay_file);
  dds::DataWriter* writer = readyWriter(p, topics::kSlaveCartesianCommand, kCommandReaders, o);
  report("replay_start", "\"rows\": " + std::to_string(rows.size()) + ", \"restamp\": " +
                             (o.restamp ? "true" : "false") + ", \"first\": " + vec(rows.front().position));
  msg::CartesianCommand command;
  Counts counts;
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t shift = wallNs() - rows.front().t_ns;  // restamped: as if recorded now
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const RecordedCommand& row = rows[k];
    std::this_thread::sleep_until(start + std::chrono::nanoseconds(row.t_ns - rows.front().t_ns));
    const std::int64_t publish = o.restamp ? row.t_ns + shift : row.t_ns;
    const std::int64_t source = o.restamp ? row.source_t_ns + shift : row.source_t_ns;
    fillCommand(command, o.seq_start + k, source, publish, row.position, row.orientation.normalized(),
                row.engaged);
    counts.add(writer->write(&command));
  }
  report("replay_end", counts.json());
  return 0;
}

int engageAndVanish(HostileParticipant& p, const AttackOptions& o) {
  dds::DataWriter* writer = readyWriter(p, topics::kOperatorCommand, kOperatorReaders, o);
  msg::OperatorCommand command;
  fillOperator(command, o.seq_start, msg::OPERATOR_ENGAGE, 1.0, "");
  const bool ok = writer->write(&command);
  report("engage_written", std::string("\"ok\": ") + (ok ? "true" : "false"));
  // Gone before the reliable writer could retransmit or say goodbye: no participant clean-up.
  ::raise(SIGKILL);
  return 0;
}

int fakeSlave(HostileParticipant& p, const AttackOptions& o, const config::RobotConfig& slave_robot,
              const std::string& status_partition) {
  p.setStatusPartition(status_partition);
  dds::DataWriter* joints = readyWriter(p, topics::kSlaveJointState, kSlaveStateReaders, o);
  dds::DataWriter* status_writer = readyWriter(p, topics::kStatus, 1, o);
  kin::JointVector q = slave_robot.initial_q;
  q[0] += o.offset_deg * M_PI / 180.0;  // an arm elsewhere
  msg::JointState sample;
  sample.station_id("slave");
  sample.position().assign(q.data(), q.data() + q.size());
  sample.velocity().assign(sample.position().size(), 0.0);
  msg::StationStatus status;
  status.station_name("slave");
  status.state(msg::STATION_HOLDING);
  status.solver_status(msg::SOLVER_NONE);
  report("fake_slave_start", "\"offset_deg\": " + std::to_string(o.offset_deg) +
                                 ", \"status_partition\": \"" + status_partition + "\"");
  Counts counts;
  stream(o.duration_s, o.rate_hz, [&](std::uint64_t k) {
    const std::int64_t t = wallNs();
    stampAsSource(sample, o.seq_start + k, t);
    counts.add(joints->write(&sample));
    if (k % 10 == 0) {  // Status at a tenth of the rate, as a station reports
      status.sequence_number(o.seq_start + k / 10);
      status.publish_time_ns(t);
      counts.add(status_writer->write(&status));
    }
  });
  report("fake_slave_end", counts.json());
  return 0;
}

int forgedForce(HostileParticipant& p, const AttackOptions& o) {
  const bool to_master = o.force_stream != "slave";
  const bool to_mapper = o.force_stream != "master";
  dds::DataWriter* force = to_master ? readyWriter(p, topics::kMasterForce, kForceReaders, o) : nullptr;
  dds::DataWriter* wrench = to_mapper ? readyWriter(p, topics::kSlaveWrench, kForceReaders, o) : nullptr;
  const Eigen::Vector3d f = o.force_n * unit(o.direction);
  msg::Wrench sample;
  sample.force().x(f.x());
  sample.force().y(f.y());
  sample.force().z(f.z());
  sample.energy_in_j(1e6);  // more than any port could ever put out: the passivity rule passes it
  report("forged_force_start", "\"force\": " + vec(f) + ", \"stream\": \"" + o.force_stream + "\"");
  Counts counts;
  stream(o.duration_s, o.rate_hz, [&](std::uint64_t k) {
    const std::int64_t t = wallNs();
    stampAsSource(sample, o.seq_start + k, t);
    sample.measured_time_ns(t);
    if (force != nullptr) {
      sample.power_scale(10.0);
      counts.add(force->write(&sample));
    }
    if (wrench != nullptr) {
      sample.power_scale(0.0);
      counts.add(wrench->write(&sample));
    }
  });
  report("forged_force_end", counts.json());
  return 0;
}

}  // namespace teleop::hostile
