#include "teleop/console/silence_watch.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "teleop/time/duration.hpp"

namespace teleop::console {

SilenceWatch::SilenceWatch(std::vector<Stream> streams, std::int64_t start_ns, RejoinPolicy policy)
    : policy_(policy), joined_ns_(start_ns), wait_(policy.first) {
  if (streams.empty()) throw std::invalid_argument("SilenceWatch: no stream to watch");
  if (policy.first.count() <= 0 || policy.longest < policy.first)
    throw std::invalid_argument("SilenceWatch: rejoin waits must be > 0 and longest >= first");
  for (Stream& s : streams) {
    if (s.bound.count() <= 0)
      throw std::invalid_argument("SilenceWatch: the silence bound of " + s.station + " " + s.what +
                                  " must be > 0");
    streams_.push_back(State{std::move(s), start_ns, false, false, 0, false});
  }
}

std::string SilenceWatch::describe(const Event& e, const std::string& since) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", e.silent_s);
  if (e.kind == Event::Kind::kWentSilent)
    return "no " + e.what + " from " + e.station + " for " + seconds + " s";
  if (e.first) return e.station + " " + e.what + " heard, " + seconds + " s after " + since;
  return e.station + " " + e.what + " heard again after " + seconds + " s of silence";
}

int SilenceWatch::find(const std::string& station, const std::string& what) const {
  for (std::size_t i = 0; i < streams_.size(); ++i)
    if (streams_[i].stream.station == station && streams_[i].stream.what == what) return static_cast<int>(i);
  return -1;
}

void SilenceWatch::heard(int index, std::int64_t now_ns) {
  if (index < 0 || index >= static_cast<int>(streams_.size())) return;
  State& s = streams_[static_cast<std::size_t>(index)];
  if (s.reported_silent && now_ns > s.last_ns) s.gap_ns = std::max(s.gap_ns, now_ns - s.last_ns);
  if (!s.ever_heard) s.first_heard = true;
  s.last_ns = std::max(s.last_ns, now_ns);
  s.ever_heard = true;
}

// A stream never heard since the last join counts from the join: a participant just created
// has had no chance to hear it before.
std::int64_t SilenceWatch::silentSinceNs(const State& s) const { return std::max(s.last_ns, joined_ns_); }

std::vector<SilenceWatch::Silent> SilenceWatch::silent(std::int64_t now_ns) const {
  std::vector<Silent> out;
  for (const State& s : streams_) {
    const std::int64_t quiet_ns = now_ns - s.last_ns;
    if (quiet_ns > s.stream.bound.count())
      out.push_back(
          Silent{s.stream.station, s.stream.what, time::toSeconds(std::chrono::nanoseconds(quiet_ns)), s.ever_heard});
  }
  return out;
}

std::vector<SilenceWatch::Event> SilenceWatch::update(std::int64_t now_ns) {
  std::vector<Event> events;
  bool any_silent = false;
  for (State& s : streams_) {
    const std::int64_t quiet_ns = now_ns - s.last_ns;
    const bool is_silent = quiet_ns > s.stream.bound.count();
    any_silent = any_silent || is_silent;
    if (is_silent && !s.reported_silent) {
      events.push_back(Event{Event::Kind::kWentSilent, s.stream.station, s.stream.what,
                             time::toSeconds(std::chrono::nanoseconds(quiet_ns)), false});
    } else if (!is_silent && s.reported_silent) {
      events.push_back(Event{Event::Kind::kHeardAgain, s.stream.station, s.stream.what,
                             time::toSeconds(std::chrono::nanoseconds(s.gap_ns)), s.first_heard});
      s.gap_ns = 0;
    }
    s.reported_silent = is_silent;
    if (!is_silent) s.first_heard = false;
  }
  if (!any_silent) wait_ = policy_.first;
  return events;
}

bool SilenceWatch::rejoinDue(std::int64_t now_ns) const {
  return std::any_of(streams_.begin(), streams_.end(), [&](const State& s) {
    return now_ns - s.last_ns > s.stream.bound.count() && now_ns - silentSinceNs(s) >= wait_.count();
  });
}

void SilenceWatch::rejoined(std::int64_t now_ns) {
  joined_ns_ = now_ns;
  wait_ = std::min(wait_ * 2, policy_.longest);
  ++rejoins_;
}

}  // namespace teleop::console
