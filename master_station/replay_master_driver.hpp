#pragma once
#include <string>
#include <vector>

#include "master_driver.hpp"

namespace teleop::master {

/// Plays a recorded joint trajectory: a CSV with header t_ns,seq,q1,...,qN (the format
/// teleop-launch records), rows in increasing time. Before start() it holds the first row;
/// after, it plays rows by their time offset from the first one and holds the last at the end.
class ReplayMasterDriver final : public MasterDriver {
 public:
  /// Reads and validates the whole file. Throws config::ConfigError naming file and line.
  ReplayMasterDriver(const std::string& path, int joint_count);

  void start(std::int64_t now_ns) override;
  bool read(std::int64_t now_ns, kin::JointVector& q, kin::JointVector& qdot) override;
  bool finished() const override { return finished_; }
  std::size_t rowCount() const { return times_ns_.size(); }

 private:
  std::vector<std::int64_t> times_ns_;
  std::vector<kin::JointVector> positions_;
  std::int64_t start_ns_ = 0;
  bool started_ = false;
  bool finished_ = false;
  std::size_t index_ = 0;
};

}  // namespace teleop::master
