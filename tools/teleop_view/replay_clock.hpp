#pragma once
#include <chrono>
#include <mutex>

namespace teleop::view {

/// Replay position in a recording of `duration` seconds: play, pause, speed and seek, driven
/// from the page (any thread); the display thread reads now(). Stops at the end.
class ReplayClock {
 public:
  explicit ReplayClock(double duration_s) : duration_s_(duration_s) {}

  void play();
  void pause();
  /// Playback speed, clamped to [0.05, 20] (x real time).
  void setSpeed(double speed);
  /// Position [s], clamped to [0, duration].
  void seek(double t_s);

  struct Reading {
    double t_s;
    bool playing;
    double speed;
  };
  Reading now();

 private:
  using Clock = std::chrono::steady_clock;
  double positionLocked(Clock::time_point at) const;

  std::mutex mutex_;
  const double duration_s_;
  double base_s_ = 0;              ///< position at base_time_
  Clock::time_point base_time_ = Clock::now();
  bool playing_ = true;
  double speed_ = 1.0;
};

}  // namespace teleop::view
