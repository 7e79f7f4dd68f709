#pragma once
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace teleop::console {

/// The streams a tool that joins a running system (viewer, console) expects, each with its
/// silence bound: which are silent now, the moments one goes silent or is heard again (to say
/// so once in the log), and when to rejoin, i.e. re-create the DDS participant, since a secured
/// participant whose handshake or discovery with one station stalled stays deaf to it until the
/// next handshake (docs/restart_recovery.md). Pure: times are CLOCK_MONOTONIC [ns] passed in.
class SilenceWatch {
 public:
  struct Stream {
    std::string station;             ///< the station that publishes it ("slave")
    std::string what;                ///< "joint state", "status"
    std::chrono::nanoseconds bound;  ///< silent once nothing arrived for longer than this
  };
  struct Silent {
    std::string station, what;
    double for_s = 0;         ///< since last heard, or since the watch (re)joined if never
    bool ever_heard = false;  ///< heard at least once since the tool started
  };
  /// Rejoin after `first` of silence since the last join; each further rejoin waits twice as
  /// long as the one before, up to `longest`; back to `first` once every stream is heard.
  struct RejoinPolicy {
    std::chrono::nanoseconds first{std::chrono::seconds(5)};
    std::chrono::nanoseconds longest{std::chrono::seconds(40)};
  };
  struct Event {
    enum class Kind { kWentSilent, kHeardAgain } kind;
    std::string station, what;
    double silent_s = 0;  ///< kWentSilent: silent so far; kHeardAgain: how long it was silent
    bool first = false;   ///< kHeardAgain: heard for the first time (silent since the start)
  };

  /// What the tools log for an event: "no status from slave for 2.0 s", "slave status heard again
  /// after 7.3 s of silence", "slave status heard, 3.3 s after <since>" (its first sample).
  static std::string describe(const Event& event, const std::string& since);

  /// Throws std::invalid_argument for an empty stream list or a bound <= 0.
  SilenceWatch(std::vector<Stream> streams, std::int64_t start_ns, RejoinPolicy policy);
  SilenceWatch(std::vector<Stream> streams, std::int64_t start_ns)
      : SilenceWatch(std::move(streams), start_ns, RejoinPolicy{}) {}

  /// Index of (station, what) among the streams; -1 if not expected.
  int find(const std::string& station, const std::string& what) const;
  /// A sample of stream `index` arrived at `now_ns`.
  void heard(int index, std::int64_t now_ns);

  /// The streams silent at `now_ns`, in the order given.
  std::vector<Silent> silent(std::int64_t now_ns) const;
  /// What changed since the last call: streams that passed their bound, streams heard again.
  std::vector<Event> update(std::int64_t now_ns);
  /// True when a stream has been silent, since it was last heard and since the last join, for
  /// the current rejoin wait: the caller re-creates its participant and calls rejoined().
  bool rejoinDue(std::int64_t now_ns) const;
  void rejoined(std::int64_t now_ns);
  int rejoins() const { return rejoins_; }

 private:
  struct State {
    Stream stream;
    std::int64_t last_ns = 0;
    bool ever_heard = false;
    bool reported_silent = false;
    std::int64_t gap_ns = 0;   ///< the silence a sample ended, until update() reports it
    bool first_heard = false;  ///< that sample was the first ever, until update() reports it
  };
  std::int64_t silentSinceNs(const State& s) const;

  std::vector<State> streams_;
  RejoinPolicy policy_;
  std::int64_t joined_ns_;
  std::chrono::nanoseconds wait_;
  int rejoins_ = 0;
};

}  // namespace teleop::console
