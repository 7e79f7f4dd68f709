#pragma once
#include <mutex>

namespace teleop::station {

/// Who runs a station's cycle: the DDS reception thread that delivered the sample it reacts to,
/// or the station's loop thread (watchdog, timers, and any sample the reception thread left).
/// Running the cycle where the sample arrives saves the hand-off to the loop thread, a thread
/// wake-up per hop (transport::Subscriber::setArrivalCycle).
///
/// One cycle at a time, and the reception thread never waits: when the loop thread holds the
/// cycle, the reception thread leaves the sample in the mailbox and the loop takes it after its
/// own cycle. The loop thread does wait for a reception cycle in progress (a few microseconds of
/// computation and writes): the latency-critical path is the reception one.
class ReceptionCycle {
 public:
  /// The loop thread's turn: blocks while a reception cycle runs. Hold it while touching the
  /// station's state; release it (unlock) while waiting for samples.
  std::unique_lock<std::mutex> loopTurn() { return std::unique_lock<std::mutex>(mutex_); }

  /// The reception thread's turn, or an unlocked lock (owns_lock() false) when the loop thread
  /// holds the cycle or the cycles were stopped. Never blocks.
  std::unique_lock<std::mutex> tryReceptionTurn() {
    std::unique_lock<std::mutex> turn(mutex_, std::try_to_lock);
    if (turn.owns_lock() && stopped_) turn.unlock();
    return turn;
  }

  /// After this returns no reception cycle runs: the one in progress, if any, has ended. Call
  /// before the station's publishers and state go (the end of run(), the destructor).
  void stop() {
    const std::lock_guard<std::mutex> turn(mutex_);
    stopped_ = true;
  }

 private:
  std::mutex mutex_;
  bool stopped_ = false;  ///< guarded by mutex_
};

}  // namespace teleop::station
