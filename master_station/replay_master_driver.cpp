#include "replay_master_driver.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "teleop/config/duration.hpp"
#include "teleop/config/config_error.hpp"

namespace teleop::master {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  return fields;
}

}  // namespace

ReplayMasterDriver::ReplayMasterDriver(const std::string& path, int joint_count) {
  std::ifstream in(path);
  if (!in) throw config::ConfigError(path + ": cannot open replay file");
  // Columns by name: a recording's master_joint_state.csv (which has more columns: writer,
  // arrival time, velocities) replays as it is.
  std::vector<std::string> wanted = {"t_ns", "seq"};
  for (int j = 1; j <= joint_count; ++j) wanted.push_back("q" + std::to_string(j));
  std::string line;
  int line_number = 1;
  if (!std::getline(in, line)) throw config::ConfigError(path + ":1: empty file (expected a header with t_ns,seq,q1..)");
  const std::vector<std::string> header = splitCsv(line);
  std::vector<std::size_t> column(wanted.size());
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    std::size_t i = 0;
    while (i < header.size() && header[i] != wanted[k]) ++i;
    if (i == header.size()) {
      throw config::ConfigError(path + ":1: header '" + line + "' has no column '" + wanted[k] + "' (expected t_ns, seq, q1..q" +
                                std::to_string(joint_count) + ")");
    }
    column[k] = i;
  }
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    const std::vector<std::string> fields = splitCsv(line);
    if (fields.size() != header.size()) {
      throw config::ConfigError(where + std::to_string(fields.size()) + " fields (expected " +
                                std::to_string(header.size()) + ", as the header)");
    }
    std::int64_t t_ns = 0;
    kin::JointVector q(joint_count);
    try {
      size_t used = 0;
      const std::string& t_text = fields[column[0]];
      t_ns = std::stoll(t_text, &used);
      if (used != t_text.size()) throw std::invalid_argument("t_ns");
      const std::string& seq_text = fields[column[1]];
      (void)std::stoull(seq_text, &used);
      if (used != seq_text.size()) throw std::invalid_argument("seq");
      for (int j = 0; j < joint_count; ++j) {
        const std::string& text = fields[column[static_cast<size_t>(j + 2)]];
        q[j] = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(q[j])) throw std::invalid_argument("q");
      }
    } catch (const std::exception&) {
      throw config::ConfigError(where + "'" + line + "' is not t_ns,seq and " + std::to_string(joint_count) +
                                " finite joint values");
    }
    if (!times_ns_.empty() && t_ns <= times_ns_.back()) {
      throw config::ConfigError(where + "time " + std::to_string(t_ns) + " does not increase");
    }
    times_ns_.push_back(t_ns);
    positions_.push_back(q);
  }
  if (times_ns_.empty()) throw config::ConfigError(path + ": no samples");
}

void ReplayMasterDriver::start(std::int64_t now_ns) {
  start_ns_ = now_ns;
  started_ = true;
}

bool ReplayMasterDriver::read(std::int64_t now_ns, kin::JointVector& q, kin::JointVector& qdot) {
  if (started_) {
    const std::int64_t elapsed = now_ns - start_ns_;
    while (index_ + 1 < times_ns_.size() && times_ns_[index_ + 1] - times_ns_.front() <= elapsed) ++index_;
    finished_ = index_ + 1 == times_ns_.size();
  }
  q = positions_[index_];
  if (index_ > 0 && started_ && !finished_) {
    const double dt = config::secondsBetween(times_ns_[index_ - 1], times_ns_[index_]);
    qdot = (positions_[index_] - positions_[index_ - 1]) / dt;
  } else {
    qdot = kin::JointVector::Zero(q.size());
  }
  return true;
}

}  // namespace teleop::master
