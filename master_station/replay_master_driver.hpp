#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "master_driver.hpp"
#include "teleop/kinematics/chain_model.hpp"

namespace teleop::master {

/// A replay file that cannot be played: the message names the file and, where it applies, the line.
class ReplayFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Plays a recorded joint trajectory: a CSV with header t_ns,seq,q1,...,qN (the format
/// teleop-launch records), rows in increasing time. Before start() it holds the first row;
/// after, it plays rows by their time offset from the first one and holds the last at the end.
/// A replay file is input from outside: it must be a regular file (no symbolic link, FIFO or
/// device), at most kMaxBytes and kMaxRows; numbers are plain decimals (no hex floats, inf or
/// nan); t_ns > 0 and increasing; seq >= 0; every joint finite and within the robot's limits.
class ReplayMasterDriver final : public MasterDriver {
 public:
  static constexpr std::size_t kMaxBytes = 256u << 20;  ///< 256 MiB
  static constexpr std::size_t kMaxRows = 4'000'000;    ///< 66 min at 1 kHz
  static constexpr std::size_t kMaxLineBytes = 64u << 10;

  /// Reads and validates the whole file. Throws ReplayFileError naming file and line.
  ReplayMasterDriver(const std::string& path, const kin::ChainModel& model);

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
