#include "teleop/station/estop_file_writer.hpp"

namespace teleop::station {

EstopFileWriter::EstopFileWriter(const EstopStateFile& file) : file_(file), thread_([this] { run(); }) {}

EstopFileWriter::~EstopFileWriter() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

std::uint64_t EstopFileWriter::post(const std::optional<EstopRecord>& record) {
  std::uint64_t number = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    wanted_ = record;
    number = ++posted_;
  }
  wake_.notify_one();
  return number;
}

void EstopFileWriter::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return applied_.load(std::memory_order_acquire) >= posted_; });
}

void EstopFileWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || applied_.load(std::memory_order_relaxed) < posted_; });
    if (applied_.load(std::memory_order_relaxed) >= posted_) return;  // stopping, nothing left to write
    // Only the newest state matters: posts made while the disk is busy are folded into one write.
    const std::optional<EstopRecord> record = wanted_;
    const std::uint64_t number = posted_;
    lock.unlock();
    const bool ok = record ? file_.write(*record) : file_.remove();
    if (!ok) failures_.fetch_add(1, std::memory_order_release);
    lock.lock();
    applied_.store(number, std::memory_order_release);
    idle_.notify_all();
  }
}

}  // namespace teleop::station
