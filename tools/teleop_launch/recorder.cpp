#include "recorder.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "teleop/console/operator_console.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/station/message_conversions.hpp"
#include "teleop/transport/topics.hpp"

namespace teleop::launch {
namespace {

// The recorder must keep every sample: deep DDS history without data-sharing, and deep mailboxes
// between the DDS thread and its poll, so a launcher descheduled for a while loses nothing.
template <class T>
transport::TopicSpec<T> deep(transport::TopicSpec<T> spec) {
  spec.mailbox_depth = 4096;
  spec.keep_all_depth = 1000;
  return spec;
}

std::ofstream openCsv(const std::string& dir, const std::string& file, const std::string& header) {
  const std::string path = (std::filesystem::path(dir) / file).string();
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.precision(10);
  out << header << '\n';
  out.flush();  // a recording killed before its first periodic flush still has its headers
  return out;
}

// Appended to every sample file's header: who wrote the sample, when the recorder received it.
constexpr const char* kOriginColumns = ",writer,arrival_mono_ns";
// slave_wrench.csv and master_force.csv (docs/recordings.md).
constexpr const char* kWrenchColumns =
    "t_ns,seq,source_t_ns,measured_t_ns,fx,fy,fz,tx,ty,tz,energy_in_j,power_scale";

std::string jointHeader(int joints) {
  std::string header = "t_ns,seq";
  for (int j = 1; j <= joints; ++j) header += ",q" + std::to_string(j);
  return header + kOriginColumns;
}

std::string withOrigin(const std::string& header) { return header + kOriginColumns; }

/// RFC 4180: in double quotes, a double quote doubled. Any text a foreign writer sends (commas,
/// quotes, newlines) stays one field.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

Recorder::Recorder(transport::Participant& participant, const config::RobotConfig& master,
                   const config::RobotConfig& slave, const std::string& out_dir)
    : master_(master),
      slave_(slave),
      master_data_(master.model),
      slave_data_(slave.model),
      master_csv_(openCsv(out_dir, "master_joint_state.csv", jointHeader(master.model.jointCount()))),
      slave_csv_(openCsv(out_dir, "slave_joint_state.csv", jointHeader(slave.model.jointCount()))),
      master_ee_csv_(
          openCsv(out_dir, "master_ee.csv", withOrigin("t_ns,seq,x,y,z,joint4_x,joint4_y,joint4_z"))),
      slave_ee_csv_(openCsv(out_dir, "slave_ee.csv", withOrigin("t_ns,seq,source_t_ns,x,y,z,qw,qx,qy,qz"))),
      command_csv_(openCsv(out_dir, "cartesian_command.csv",
                           withOrigin("t_ns,seq,source_t_ns,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,engaged"))),
      status_csv_(openCsv(
          out_dir, "status.csv",
          withOrigin(
              "t_ns,station,state,solver_status,residual,min_singular_value,tracking_error_m,"
              "received,rejected,stale,hop_latency_last_ns,source_latency_last_ns,future,foreign_writer,"
              "unsafe,dropped,hold_reason,message,estop_latched_ns,command_sequence,command_result,"
              "command_note,commands_refused,secured,feedback"))),
      latency_csv_(openCsv(out_dir, "latency.csv", withOrigin("t_ns,seq,source_t_ns,e2e_ns"))),
      wrench_csv_(openCsv(out_dir, "slave_wrench.csv", withOrigin(kWrenchColumns))),
      force_csv_(openCsv(out_dir, "master_force.csv", withOrigin(kWrenchColumns))) {
  latencies_ns_.reserve(1 << 16);
  sources_.push_back(std::make_unique<Source>(participant, nullptr));
}

Recorder::~Recorder() = default;

Recorder::Source::Source(transport::Participant& participant,
                         std::unique_ptr<transport::Participant> owned_participant)
    : owned(std::move(owned_participant)),
      master_sub(participant, deep(transport::topics::kMasterJointState)),
      slave_sub(participant, deep(transport::topics::kSlaveJointState)),
      command_sub(participant, deep(transport::topics::kSlaveCartesianCommand)),
      status_sub(participant, deep(transport::topics::kStatus)),
      wrench_sub(participant, deep(transport::topics::kSlaveWrench)),
      force_sub(participant, deep(transport::topics::kMasterForce)) {}

std::string Recorder::join(const transport::TransportConfig& config) {
  if (!canJoin()) return "already listening through " + std::to_string(sources_.size()) + " participants";
  try {
    auto participant = std::make_unique<transport::Participant>(config);
    transport::Participant& ref = *participant;
    sources_.push_back(std::make_unique<Source>(ref, std::move(participant)));
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

std::vector<std::uint64_t> Recorder::samplesByParticipant() const {
  std::vector<std::uint64_t> out;
  for (const auto& source : sources_) out.push_back(source->first_deliveries);
  return out;
}

bool Recorder::firstDelivery() {
  std::uint64_t& newest = newest_written_[origin_.writer_guid];
  if (origin_.writer_sequence != 0 && origin_.writer_sequence <= newest) {
    ++duplicates_;
    return false;
  }
  newest = std::max(newest, origin_.writer_sequence);
  writer_text_ = transport::toString(origin_.writer_guid);
  return true;
}

void Recorder::poll() {
  for (const auto& source : sources_) {
    std::uint64_t& first = source->first_deliveries;
    drain(source->master_sub, joint_msg_, first, [&] { writeMaster(joint_msg_); });
    drain(source->slave_sub, joint_msg_, first, [&] { writeSlave(joint_msg_); });
    drain(source->command_sub, command_msg_, first, [&] { writeCommand(command_msg_); });
    drain(source->status_sub, status_msg_, first, [&] { writeStatus(status_msg_); });
    drain(source->wrench_sub, wrench_msg_, first, [&] {
      writeWrench(wrench_csv_, wrench_msg_);
      ++wrench_rows_;
    });
    drain(source->force_sub, wrench_msg_, first, [&] {
      writeWrench(force_csv_, wrench_msg_);
      ++force_rows_;
    });
  }
}

void Recorder::endRow(std::ofstream& out) const {
  out << ',' << writer_text_ << ',' << origin_.arrival_mono_ns << '\n';
}

void Recorder::flush() {
  for (std::ofstream* out : {&master_csv_, &slave_csv_, &master_ee_csv_, &slave_ee_csv_, &command_csv_,
                             &status_csv_, &latency_csv_, &wrench_csv_, &force_csv_}) {
    out->flush();
  }
}

void Recorder::writeMaster(const msg::JointState& sample) {
  master_csv_ << sample.source_time_ns() << ',' << sample.sequence_number();
  for (double q : sample.position()) master_csv_ << ',' << q;
  endRow(master_csv_);
  ++master_rows_;
  kin::JointVector q;
  if (!station::jointsFromMessage(sample, master_.model.jointCount(), q)) return;  // recorded raw, no FK
  kin::forwardKinematics(master_.model, q, master_data_);
  const Eigen::Vector3d p = master_data_.base_T_ee().translation();
  const Eigen::Vector3d joint4 =
      master_data_.base_T_frame[3].translation();  // joint four's centre (Table 3.1)
  master_ee_csv_ << sample.source_time_ns() << ',' << sample.sequence_number() << ',' << p.x() << ',' << p.y()
                 << ',' << p.z() << ',' << joint4.x() << ',' << joint4.y() << ',' << joint4.z();
  endRow(master_ee_csv_);
}

void Recorder::writeSlave(const msg::JointState& sample) {
  slave_csv_ << sample.publish_time_ns() << ',' << sample.sequence_number();
  for (double q : sample.position()) slave_csv_ << ',' << q;
  endRow(slave_csv_);
  ++slave_rows_;
  kin::JointVector q;
  if (!station::jointsFromMessage(sample, slave_.model.jointCount(), q)) return;
  kin::forwardKinematics(slave_.model, q, slave_data_);
  const Eigen::Vector3d p = slave_data_.base_T_ee().translation();
  const Eigen::Quaterniond r(slave_data_.base_T_ee().linear());
  slave_ee_csv_ << sample.publish_time_ns() << ',' << sample.sequence_number() << ','
                << sample.source_time_ns() << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << r.w()
                << ',' << r.x() << ',' << r.y() << ',' << r.z();
  endRow(slave_ee_csv_);
  if (sample.source_time_ns() != 0 && sample.source_time_ns() != last_slave_source_ns_) {
    const std::int64_t e2e = sample.publish_time_ns() - sample.source_time_ns();
    latency_csv_ << sample.publish_time_ns() << ',' << sample.sequence_number() << ','
                 << sample.source_time_ns() << ',' << e2e;
    endRow(latency_csv_);
    if (latencies_ns_.size() < latencies_ns_.capacity()) latencies_ns_.push_back(e2e);
    last_slave_source_ns_ = sample.source_time_ns();
  }
}

void Recorder::writeCommand(const msg::CartesianCommand& sample) {
  const msg::Pose& pose = sample.base_T_target();
  command_csv_ << sample.publish_time_ns() << ',' << sample.sequence_number() << ','
               << sample.source_time_ns() << ',' << pose.position().x() << ',' << pose.position().y() << ','
               << pose.position().z() << ',' << pose.orientation().w() << ',' << pose.orientation().x() << ','
               << pose.orientation().y() << ',' << pose.orientation().z();
  for (double v : sample.twist()) command_csv_ << ',' << v;
  command_csv_ << ',' << (sample.engaged() ? 1 : 0);
  endRow(command_csv_);
  ++command_rows_;
}

void Recorder::writeStatus(const msg::StationStatus& s) {
  ++status_rows_[s.station_name().to_string()];
  status_csv_ << s.publish_time_ns() << ',' << quoted(s.station_name().to_string()) << ','
              << console::toString(s.state()) << ',' << console::toString(s.solver_status()) << ','
              << s.residual() << ',' << s.min_singular_value() << ',' << s.tracking_error_m() << ','
              << s.received_count() << ',' << s.rejected_count() << ',' << s.stale_count() << ','
              << s.hop_latency_last_ns() << ',' << s.source_latency_last_ns() << ',' << s.future_count()
              << ',' << s.foreign_writer_count() << ',' << s.unsafe_count() << ',' << s.dropped_count() << ','
              << quoted(s.hold_reason().to_string()) << ',' << quoted(s.message().to_string()) << ','
              << s.estop_latched_ns() << ',' << s.command_sequence() << ','
              << console::toString(s.command_result()) << ',' << quoted(s.command_note().to_string()) << ','
              << s.command_refused_count() << ',' << (s.secured() ? 1 : 0) << ',' << s.feedback_count();
  endRow(status_csv_);
}

void Recorder::writeWrench(std::ofstream& out, const msg::Wrench& s) {
  out << s.publish_time_ns() << ',' << s.sequence_number() << ',' << s.source_time_ns() << ','
      << s.measured_time_ns() << ',' << s.force().x() << ',' << s.force().y() << ',' << s.force().z() << ','
      << s.torque().x() << ',' << s.torque().y() << ',' << s.torque().z() << ',' << s.energy_in_j() << ','
      << s.power_scale();
  endRow(out);
}

}  // namespace teleop::launch
