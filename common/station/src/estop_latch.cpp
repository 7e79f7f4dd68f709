#include "teleop/station/estop_latch.hpp"

#include <algorithm>

#include "teleop/transport/wall_clock.hpp"

namespace teleop::station {

EstopLatch::EstopLatch(const std::string& state_dir, const std::string& station_name,
                       std::int64_t max_clock_skew_ns, std::int64_t now_wall_ns)
    : file_(state_dir, station_name), max_clock_skew_ns_(max_clock_skew_ns) {
  // An e-stop from before this start: a RESET must be written after its recorded time, or after
  // this start when the file does not say (the e-stop was surely written before it).
  if (const auto record = file_.read(now_wall_ns, start_problem_)) {
    record_ = *record;
    single_writer_ = record_.writer.has_value();
    latched_ = true;
    latched_at_start_ = true;
    pending_start_trip_ = true;
    dirty_ = !start_problem_.empty();  // replace what was there by a valid record, if it can be
  }
}

void EstopLatch::onOperatorCommandArrival(void* context, const msg::OperatorCommand& command,
                                          const transport::SampleOrigin& /*origin*/) {
  if (command.kind() != msg::OPERATOR_ESTOP) return;
  auto& latch = *static_cast<EstopLatch*>(context);
  const std::int64_t now = transport::wallClockNs();
  const std::int64_t latched_at =
      std::clamp(command.publish_time_ns(), now - latch.max_clock_skew_ns_, now + latch.max_clock_skew_ns_);
  std::int64_t posted = latch.posted_latched_at_ns_.load(std::memory_order_relaxed);
  while (posted < latched_at &&
         !latch.posted_latched_at_ns_.compare_exchange_weak(posted, latched_at, std::memory_order_relaxed)) {
  }
  // After the time: the loop that sees this count also sees the time.
  latch.arrived_.fetch_add(1, std::memory_order_release);
}

void EstopLatch::latchAt(std::int64_t latched_at_ns) {
  if (latched_) {
    if (latched_at_ns > record_.latched_at_ns) {
      record_.latched_at_ns = latched_at_ns;
      dirty_ = true;
    }
    return;
  }
  latched_ = true;
  record_ = EstopRecord{latched_at_ns, std::nullopt, 0};
  single_writer_ = true;  // until an ESTOP of another writer, or one never taken, says otherwise
  estops_arrived_ = 0;
  estops_noted_ = 0;
  dirty_ = true;
  last_write_ns_ = kNone;  // a new e-stop is written at once
  latch_post_ = 0;
}

bool EstopLatch::takeTrip(std::int64_t now_wall_ns) {
  const std::uint64_t arrived = arrived_.load(std::memory_order_acquire);
  const std::int64_t posted = posted_latched_at_ns_.exchange(kNone, std::memory_order_relaxed);
  folded_latched_at_ns_ = std::max(folded_latched_at_ns_, posted);
  const bool tripped = arrived != taken_ || pending_start_trip_;
  pending_start_trip_ = false;
  if (arrived == taken_) return tripped;
  const std::uint64_t new_estops = arrived - taken_;
  taken_ = arrived;
  // The posted times wait in folded_latched_at_ns_ until their count is seen; should none be
  // there, the e-stop counts as written skew before now.
  const std::int64_t latched_at =
      folded_latched_at_ns_ != kNone ? folded_latched_at_ns_ : now_wall_ns - max_clock_skew_ns_;
  folded_latched_at_ns_ = kNone;
  latchAt(latched_at);
  estops_arrived_ += new_estops;
  return true;
}

void EstopLatch::noteEstop(const msg::OperatorCommand& command, const transport::SampleOrigin& origin,
                           std::int64_t now_wall_ns) {
  // The sample's arrival was counted before it was queued: a trip not seen yet is seen now.
  takeTrip(now_wall_ns);
  if (!latched_) {  // an ESTOP whose arrival was never counted: latched all the same, writer unknown
    latchAt(now_wall_ns - max_clock_skew_ns_);
    single_writer_ = false;
  }
  ++estops_noted_;
  if (!record_.writer) {
    if (single_writer_) {
      record_.writer = origin.writer_guid;
      record_.sequence = command.sequence_number();
      dirty_ = true;
    }
  } else if (*record_.writer != origin.writer_guid) {
    single_writer_ = false;
    record_.writer.reset();
    dirty_ = true;
  } else if (command.sequence_number() > record_.sequence) {
    record_.sequence = command.sequence_number();
    dirty_ = true;
  }
}

bool EstopLatch::resetClears(const msg::OperatorCommand& command,
                             const transport::SampleOrigin& origin) const {
  if (!latched_) return true;
  if (command.publish_time_ns() > record_.latched_at_ns) return true;
  // Every ESTOP that arrived was taken from the queue and came from this RESET's writer: its
  // sequence orders them, whatever its clock says.
  const bool all_from_one_writer =
      single_writer_ && record_.writer.has_value() && estops_noted_ >= estops_arrived_;
  return all_from_one_writer && *record_.writer == origin.writer_guid &&
         command.sequence_number() > record_.sequence;
}

void EstopLatch::clear() {
  latched_ = false;
  latched_at_start_ = false;
  pending_start_trip_ = false;
  dirty_ = false;
  record_ = EstopRecord{};
  single_writer_ = false;
  last_write_ns_ = kNone;
  latch_post_ = 0;
  writer_.post(std::nullopt);
}

void EstopLatch::persist(std::int64_t now_wall_ns) {
  const std::uint64_t failures = writer_.failures();
  if (failures != failures_seen_) {
    failures_seen_ = failures;
    if (latched_) dirty_ = true;  // written again after the period
  }
  if (!latched_ || !dirty_) return;
  if (last_write_ns_ != kNone && now_wall_ns - last_write_ns_ < kRewritePeriodNs &&
      now_wall_ns >= last_write_ns_) {
    return;  // written within the period: the change waits for the next one
  }
  last_write_ns_ = now_wall_ns;
  const std::uint64_t post = writer_.post(record_);
  if (latch_post_ == 0) latch_post_ = post;
  dirty_ = false;
}

bool EstopLatch::settled() const {
  return latched_ && (latched_at_start_ || (latch_post_ != 0 && writer_.done(latch_post_)));
}

}  // namespace teleop::station
