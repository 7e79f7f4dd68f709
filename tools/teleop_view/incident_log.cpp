#include "incident_log.hpp"

#include <cstdio>

namespace teleop::view {
namespace {

struct Description {
  const char* label;  ///< summary()
  const char* what;   ///< the log line
  const char* why;
};

// Indexed by Incident.
constexpr std::array<Description, kIncidentKinds> kDescriptions = {{
    {"foreign Host", "refused a request with a foreign Host",
     "not this server's address: a page reached through another name (DNS rebinding?); --allow-origin adds "
     "one"},
    {"foreign Origin", "refused a request from a foreign Origin",
     "a page of another site, or a WebSocket without Origin; --allow-origin adds one"},
    {"no token", "refused a request without the run's token",
     "bound beyond 127.0.0.1: open the URL teleop-view printed (it carries ?token=)"},
    {"not served", "refused a file name",
     "only the files listed in the page's folder at start-up are served"},
    {"over the connection cap", "closed a connection over the cap", "--max-connections"},
    {"too large", "closed a connection whose request or WebSocket message was over its size limit",
     "4 KiB per WebSocket message, 4 KiB per request body"},
    {"bad control message", "ignored a WebSocket message",
     "not a control message: no JSON object, nested too deep or no known cmd"},
    {"slow client", "closed a slow client's connection",
     "a request not read, a frame not written or a ping not answered within --client-timeout-s"},
    {"accept error", "accept failed", "retried after a back-off (50 ms doubling to 1 s)"},
}};

/// The client's text, printable ASCII only and at most 80 characters: a log line stays one line.
std::string printable(std::string_view text) {
  std::string out;
  for (char c : text.substr(0, 80)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (text.size() > 80) out += "...";
  return out;
}

}  // namespace

void IncidentLog::note(Incident kind, std::string_view detail) {
  const std::size_t i = index(kind);
  const std::uint64_t count = counts_[i].fetch_add(1, std::memory_order_relaxed) + 1;
  const auto now = Clock::now();
  if (!ever_logged_[i] || now - last_line_[i] >= period_) writeLine(kind, detail, count - logged_[i], now);
}

void IncidentLog::flush() {
  const auto now = Clock::now();
  for (std::size_t i = 0; i < kIncidentKinds; ++i) {
    const std::uint64_t count = counts_[i].load(std::memory_order_relaxed);
    if (count > logged_[i] && now - last_line_[i] >= period_) {
      writeLine(static_cast<Incident>(i), {}, count - logged_[i], now);
    }
  }
}

void IncidentLog::writeLine(Incident kind, std::string_view detail, std::uint64_t since_last,
                            Clock::time_point now) {
  const std::size_t i = index(kind);
  const Description& d = kDescriptions[i];
  const std::uint64_t count = counts_[i].load(std::memory_order_relaxed);
  const std::string shown = detail.empty() ? "" : " ('" + printable(detail) + "')";
  if (!ever_logged_[i]) {
    std::fprintf(stderr, "teleop-view: %s%s: %s; more of these are counted and logged at most every %lld s\n",
                 d.what, shown.c_str(), d.why,
                 static_cast<long long>(std::chrono::duration_cast<std::chrono::seconds>(period_).count()));
  } else {
    std::fprintf(stderr, "teleop-view: %s: %llu more since the last report%s, %llu in all\n", d.what,
                 static_cast<unsigned long long>(since_last), shown.c_str(),
                 static_cast<unsigned long long>(count));
  }
  ever_logged_[i] = true;
  logged_[i] = count;
  last_line_[i] = now;
}

std::string IncidentLog::summary() const {
  std::string out;
  for (std::size_t i = 0; i < kIncidentKinds; ++i) {
    const std::uint64_t count = counts_[i].load(std::memory_order_relaxed);
    if (count == 0) continue;
    out += (out.empty() ? "" : ", ") + std::to_string(count) + " " + kDescriptions[i].label;
  }
  return out.empty() ? "none" : out;
}

}  // namespace teleop::view
