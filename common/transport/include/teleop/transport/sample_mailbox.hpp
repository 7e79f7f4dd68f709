#pragma once
#include <cstddef>
#include <cstdint>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <utility>
#include <vector>

namespace teleop::transport {

/// Fixed-capacity FIFO of samples between a producer thread (a Fast DDS listener) and the
/// application's loop. When full, a new sample replaces the oldest one (of its own source, with
/// the fair push()), so with capacity 1 it is a latest-sample mailbox. Samples move in and out
/// by swap: after the first few cycles the slots' buffers are reused and neither push() nor
/// take() allocates. The mutex is held only for a few swaps and index updates.
template <class T>
class SampleMailbox {
 public:
  /// @param capacity number of slots, at least 1 (allocated here, set-up only).
  explicit SampleMailbox(std::size_t capacity) : slots_(capacity == 0 ? 1 : capacity) {}

  /// Stores `sample` as the newest entry and, with `wake`, wakes a waitUntil(). `sample` receives
  /// an unspecified old value (a recycled buffer). Real-time safe.
  void push(T& sample, bool wake = true) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t capacity = slots_.size();
    if (count_ == capacity) {
      // Full: the oldest entry gives way to the newest.
      head_ = (head_ + 1) % capacity;
      --count_;
      ++overwritten_;
    }
    using std::swap;
    swap(slots_[(head_ + count_) % capacity], sample);
    ++count_;
    if (wake) arrived_.notify_one();
  }

  /// As push(), fair between sources: when full, the new sample replaces the oldest stored one
  /// of its own source (`same_source(stored, sample)`), and only a source with none stored
  /// pushes out the oldest entry. A source that floods the mailbox thus drops its own samples,
  /// never another source's newest one (a second DDS writer cannot starve the first). Real-time
  /// safe: at most `capacity` swaps.
  template <class SameSource>
  void push(T& sample, bool wake, SameSource&& same_source) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t capacity = slots_.size();
    using std::swap;
    if (count_ == capacity) {
      std::size_t victim = 0;  // position from the oldest; 0: the oldest entry
      for (std::size_t k = 0; k < count_; ++k) {
        if (same_source(slots_[(head_ + k) % capacity], sample)) {
          victim = k;
          break;
        }
      }
      // Close the gap: the entries after the victim move one slot toward the oldest.
      for (std::size_t k = victim; k + 1 < count_; ++k)
        swap(slots_[(head_ + k) % capacity], slots_[(head_ + k + 1) % capacity]);
      --count_;
      ++overwritten_;
    }
    swap(slots_[(head_ + count_) % capacity], sample);
    ++count_;
    if (wake) arrived_.notify_one();
  }

  /// Wakes a waitUntil() for samples pushed without `wake`. Real-time safe.
  void wake() { arrived_.notify_one(); }

  /// Blocks until a sample is stored or `deadline` passes; true if one is there. Lets a loop
  /// react to a sample at once instead of at its next tick. Real-time safe (no allocation).
  template <class Clock, class Duration>
  bool waitUntil(const std::chrono::time_point<Clock, Duration>& deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    return arrived_.wait_until(lock, deadline, [this] { return count_ > 0; });
  }

  /// Moves the oldest stored sample into `out`. Returns false, leaving `out` untouched, when
  /// empty. Real-time safe.
  bool take(T& out) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (count_ == 0) {
      return false;
    }
    using std::swap;
    swap(slots_[head_], out);
    head_ = (head_ + 1) % slots_.size();
    --count_;
    return true;
  }

  /// Samples stored and not yet taken.
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

  std::size_t capacity() const { return slots_.size(); }

  /// Samples dropped because the mailbox was full (the application did not take them in time).
  std::uint64_t overwrittenCount() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return overwritten_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<T> slots_;
  std::size_t head_ = 0;   ///< index of the oldest stored sample
  std::size_t count_ = 0;  ///< stored samples
  std::uint64_t overwritten_ = 0;
};

}  // namespace teleop::transport
