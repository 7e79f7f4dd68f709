#include "replay_clock.hpp"

#include <algorithm>
#include <cmath>

namespace teleop::view {

double ReplayClock::positionLocked(Clock::time_point at) const {
  if (!playing_) return base_s_;
  const double t = base_s_ + speed_ * std::chrono::duration<double>(at - base_time_).count();
  return std::clamp(t, 0.0, duration_s_);
}

void ReplayClock::play() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  base_s_ = positionLocked(now);
  if (base_s_ >= duration_s_) base_s_ = 0;  // play at the end starts again
  base_time_ = now;
  playing_ = true;
}

void ReplayClock::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  base_s_ = positionLocked(now);
  base_time_ = now;
  playing_ = false;
}

void ReplayClock::setSpeed(double speed) {
  if (!std::isfinite(speed)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  base_s_ = positionLocked(now);
  base_time_ = now;
  speed_ = std::clamp(speed, 0.05, 20.0);
}

void ReplayClock::seek(double t_s) {
  if (!std::isfinite(t_s)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  base_s_ = std::clamp(t_s, 0.0, duration_s_);
  base_time_ = Clock::now();
}

ReplayClock::Reading ReplayClock::now() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = Clock::now();
  Reading r{positionLocked(now), playing_, speed_};
  if (playing_ && r.t_s >= duration_s_) {  // at the end: stop there
    base_s_ = duration_s_;
    base_time_ = now;
    playing_ = false;
    r.playing = false;
  }
  return r;
}

}  // namespace teleop::view
