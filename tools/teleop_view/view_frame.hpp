#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "teleop/console/silence_watch.hpp"

namespace teleop::view {

/// A joint state as the page draws it: q [rad] of one arm and the sample's identity.
struct JointSample {
  std::int64_t t_ns = 0;         ///< master: source time; slave: publish time (docs/recordings.md)
  std::int64_t source_t_ns = 0;  ///< slave: source time of the master sample behind its command
  std::uint64_t seq = 0;
  std::vector<double> q;
};

/// A Cartesian command: the target EE position in the slave base frame [m].
struct CommandSample {
  std::int64_t t_ns = 0;
  std::uint64_t seq = 0;
  std::array<double, 3> p{};
  bool engaged = false;
};

/// A force feedback wrench's force [N] (docs/bilateral.md): the slave's contact (Titan base
/// frame) or the force for the operator (WAM base frame), with its publish time.
struct ForceSample {
  std::int64_t t_ns = 0;
  std::array<double, 3> force{};
};

/// One station's last Status report, the fields of the page's status panel.
struct StationSample {
  std::int64_t t_ns = 0;
  std::string state, solver_status, hold_reason, message;
  double residual = 0, min_singular_value = 0, tracking_error_m = 0;
  std::int64_t hop_latency_last_ns = 0, source_latency_last_ns = 0;
  std::uint64_t received = 0, rejected = 0, stale = 0, dropped = 0, unsafe = 0;
  /// Whether the station runs with DDS Security (StationStatus.secured); unknown in a recording
  /// made before status.csv had the column.
  std::optional<bool> secured;
};

/// The master's desired and IK-actual EE [m], WAM base frame, and its active constraint: only the
/// sim driver's master_desired.csv has them (replay), they never cross DDS.
struct DesiredSample {
  std::array<double, 3> desired{}, actual{};
  std::string active_constraint;
};

/// Samples lost per stream: gaps in the sequence numbers seen so far.
struct LostCounts {
  std::uint64_t master = 0, slave = 0, command = 0;
};

/// A station the live viewer expects but has not heard for longer than a stream's bound.
struct SilentStation {
  std::string station;
  std::vector<std::string> streams;  ///< its silent streams ("joint state", "status")
  bool all = false;                  ///< every stream the viewer expects of it is silent
  double for_s = 0;                  ///< the shortest silence among those streams [s]
  bool ever_heard = false;           ///< one of them was heard since the viewer started
  std::string text;                  ///< what the page and the log say: "no data from slave for 3.2 s"
};

/// Groups a SilenceWatch's silent streams by station, in the order of `expected`.
std::vector<SilentStation> silentStations(const std::vector<console::SilenceWatch::Silent>& silent,
                                          const std::vector<console::SilenceWatch::Stream>& expected);

/// What the page shows at one display frame, live or replayed.
struct ViewFrame {
  std::string mode;       ///< "live" | "replay"
  double t_s = 0;         ///< replay: position in the recording; live: since the viewer started [s]
  double duration_s = 0;  ///< replay only
  bool playing = false;   ///< replay only
  double speed = 1;       ///< replay only
  std::optional<JointSample> master, slave;
  std::optional<CommandSample> command;
  std::optional<DesiredSample> desired;
  std::optional<ForceSample> slave_wrench, master_force;  ///< force feedback on only
  std::optional<std::int64_t> e2e_ns;  ///< last end-to-end latency (master sample -> slave applied)
  LostCounts lost;
  std::map<std::string, StationSample> stations;
  std::vector<SilentStation> silent;  ///< live only
  int rejoins = 0;                    ///< live only: participants re-created after a silence
  std::int64_t frame_mono_ns = 0;     ///< when this frame was built (CLOCK_MONOTONIC of the viewer)
};

nlohmann::json toJson(const ViewFrame& frame);

}  // namespace teleop::view
