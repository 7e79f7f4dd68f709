#pragma once
#include <atomic>
#include <cstdint>
#include <limits>
#include <string>

#include "teleop/msg/OperatorCommand.h"
#include "teleop/station/estop_file_writer.hpp"
#include "teleop/station/estop_state_file.hpp"
#include "teleop/transport/sample_origin.hpp"

namespace teleop::station {

/// A station's emergency stop: latched the moment an ESTOP arrives (on the DDS reception thread,
/// so no queue can hold it back or drop it), kept on disk so that it survives a restart, and
/// cleared only by a RESET written after it.
///
/// "Written after" must hold whatever the console's history (transient local) replays and in
/// whatever order, so the latch remembers when it counts as written and who wrote it:
/// - The latch time is the ESTOP's own stamp, but never earlier than max_clock_skew before it
///   arrived (an old ESTOP from history, or a console whose clock runs behind, counts as new)
///   and never later than max_clock_skew after (a console whose clock runs ahead cannot make
///   it unclearable). It only grows while latched.
/// - A RESET clears it when stamped after the latch time (the console layer refuses RESETs
///   stamped beyond now + max_clock_skew), or, when every ESTOP of the latch came from one
///   writer, when it is that writer's with a later sequence number (DDS keeps one writer's order).
/// Any ESTOP latches, whatever station it names and however old it is.
class EstopLatch {
 public:
  static constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::min();
  /// A changed latch is rewritten at most this often (a storm of ESTOPs costs a write a second).
  static constexpr std::int64_t kRewritePeriodNs = 1'000'000'000;

  /// Reads the state file: anything there means e-stopped (EstopStateFile). Throws
  /// std::runtime_error naming the path when the state directory is unusable (set-up only).
  EstopLatch(const std::string& state_dir, const std::string& station_name, std::int64_t max_clock_skew_ns,
             std::int64_t now_wall_ns);

  /// Subscriber arrival hook (reception thread): an ESTOP posts its latch time and trips the
  /// loop. Real-time safe.
  static void onOperatorCommandArrival(void* latch, const msg::OperatorCommand& command,
                                       const transport::SampleOrigin& origin);

  /// Loop: true when an ESTOP arrived since the last call, or the file said so at start-up;
  /// then the station is latched.
  bool takeTrip(std::int64_t now_wall_ns);
  /// Loop: an ESTOP sample taken from the command queue (after takeTrip saw it arrive): its
  /// writer and sequence number join the latch.
  void noteEstop(const msg::OperatorCommand& command, const transport::SampleOrigin& origin,
                 std::int64_t now_wall_ns);
  /// Loop: whether this RESET was written after the latch (see the class comment). True when
  /// nothing is latched.
  bool resetClears(const msg::OperatorCommand& command, const transport::SampleOrigin& origin) const;
  /// Loop, after a RESET that clears: unlatches and has the state file removed (by the writer
  /// thread; a removal that fails counts in writeFailures(), and a restart starts e-stopped again).
  void clear();
  /// Loop, every poll: has the state file written when the latch changed (at once the first
  /// time, then at most every kRewritePeriodNs; a failed write again after the period). Posts to
  /// the writer thread: no I/O here.
  void persist(std::int64_t now_wall_ns);
  /// Whether the state file has been written for the current latch, or its write failed (which
  /// writeFailures() counts): from then on the e-stop may be acknowledged as kept. True for an
  /// e-stop found at start-up (something is at the path).
  bool settled() const;
  /// State file writes and removals that failed so far.
  std::uint64_t writeFailures() const { return writer_.failures(); }
  /// Blocks until the state file holds what the latch posted last (tests).
  void flush() { writer_.flush(); }

  bool latched() const { return latched_; }
  /// When the e-stop counts as written [ns, wall clock]; kNone when not latched.
  std::int64_t latchedAtNs() const { return latched_ ? record_.latched_at_ns : kNone; }
  bool latchedAtStart() const { return latched_at_start_; }
  /// Why the state file found at start counts as an e-stop though it is no valid record.
  const std::string& startProblem() const { return start_problem_; }
  const std::string& path() const { return file_.path(); }

 private:
  /// Latches (or moves the latch time later) at latched_at_ns.
  void latchAt(std::int64_t latched_at_ns);

  EstopStateFile file_;
  EstopFileWriter writer_{file_};
  std::int64_t max_clock_skew_ns_;
  bool latched_ = false;
  bool latched_at_start_ = false;
  bool pending_start_trip_ = false;
  std::string start_problem_;
  EstopRecord record_;
  /// Every ESTOP of the latch came from record_.writer and was taken from the queue.
  bool single_writer_ = false;
  std::uint64_t estops_arrived_ = 0;  ///< since latched: counted by takeTrip
  std::uint64_t estops_noted_ = 0;    ///< since latched: taken from the queue (noteEstop)
  bool dirty_ = false;                ///< record_ differs from the file
  std::int64_t last_write_ns_ = kNone;
  std::uint64_t latch_post_ = 0;     ///< the writer's number of this latch's first write; 0: none yet
  std::uint64_t failures_seen_ = 0;  ///< writer failures persist() has acted on
  std::int64_t folded_latched_at_ns_ = kNone;  ///< posted times not yet part of a trip
  // Written on the reception thread.
  std::atomic<std::uint64_t> arrived_{0};
  std::atomic<std::int64_t> posted_latched_at_ns_{kNone};
  std::uint64_t taken_ = 0;
};

}  // namespace teleop::station
