#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "view_frame.hpp"

namespace teleop::view {

/// A recording folder of teleop-launch (docs/recordings.md) in memory, for replay. Loading never
/// throws on bad content: every unusable file or row is one line of problems() (file, line, what
/// was expected; the file named relative to the recording folder, so the page gets no absolute
/// path), and the rest replays.
class Recording {
 public:
  /// @param master_joints, slave_joints joint counts of the deployment's robots: a joint-state
  ///        file with other columns is reported.
  Recording(const std::string& dir, int master_joints, int slave_joints);

  const std::vector<std::string>& problems() const { return problems_; }
  /// Earliest sample time [ns, wall clock]: replay time 0.
  std::int64_t startNs() const { return start_ns_; }
  double durationS() const { return duration_s_; }
  /// The latest sample of every stream at replay time t [s] (samples with t_ns <= start + t).
  ViewFrame frameAt(double t_s) const;
  /// The paths of the whole run for the page, as [t_s, x, y, z] rows: master desired and IK
  /// actual (WAM base frame), slave commanded (Titan base frame). The arms' actual EE paths the
  /// page computes from the joint rows with its own FK.
  nlohmann::json pathsJson() const;
  /// Every joint row as [t_s, q...] (the page's FK draws the actual EE paths from these).
  nlohmann::json jointsJson() const;

 private:
  template <class T>
  struct Stream {
    std::vector<std::int64_t> t_ns;   ///< sorted
    std::vector<T> rows;
    std::vector<std::uint64_t> lost;  ///< seq gaps up to and including the row
  };
  /// `file`: a name in the recording folder.
  std::string pathOf(const std::string& file) const;
  void loadJoints(const std::string& file, int joints, bool slave, Stream<JointSample>& out);
  void loadCommands(const std::string& file);
  void loadStatus(const std::string& file);
  void loadDesired(const std::string& file);
  void loadLatency(const std::string& file);
  void loadForce(const std::string& file, Stream<ForceSample>& out);

  std::string dir_;
  std::vector<std::string> problems_;
  Stream<JointSample> master_, slave_;
  Stream<CommandSample> commands_;
  Stream<std::pair<std::string, StationSample>> status_;
  Stream<DesiredSample> desired_;
  Stream<std::int64_t> latency_;
  Stream<ForceSample> slave_wrench_, master_force_;
  std::int64_t start_ns_ = 0;
  double duration_s_ = 0;
};

}  // namespace teleop::view
