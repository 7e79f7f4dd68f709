#pragma once
#include <atomic>
#include <cstdint>

namespace teleop::driver {

/// One value handed from one writer thread to one reader thread, newest wins: neither side
/// waits, allocates or locks. Three slots: the writer fills its own and swaps it with the middle
/// one; the reader swaps its own with the middle one when the writer has put a new value there.
/// T is copied (a plain struct such as teleop_driver_state).
template <class T>
class TripleBuffer {
 public:
  explicit TripleBuffer(const T& initial = T{}) : slots_{initial, initial, initial} {}

  /// Writer side: `value` becomes the newest.
  void write(const T& value) {
    slots_[back_] = value;
    back_ = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel) & kIndex;
  }

  /// Reader side: the newest value into `value`; true if it is new since the last read.
  bool read(T& value) {
    const bool fresh = (middle_.load(std::memory_order_acquire) & kFresh) != 0;
    if (fresh) front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    value = slots_[front_];
    return fresh;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3, kFresh = 0x4;
  T slots_[3];
  std::uint8_t back_ = 0;                ///< the writer's slot
  std::atomic<std::uint8_t> middle_{1};  ///< the slot in between, and whether it is new
  std::uint8_t front_ = 2;               ///< the reader's slot
};

}  // namespace teleop::driver
