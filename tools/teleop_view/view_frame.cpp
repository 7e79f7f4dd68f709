#include "view_frame.hpp"

#include <algorithm>
#include <cstdio>

namespace teleop::view {
namespace {

nlohmann::json jointJson(const JointSample& s) {
  return {{"t_ns", s.t_ns}, {"source_t_ns", s.source_t_ns}, {"seq", s.seq}, {"q", s.q}};
}

nlohmann::json forceJson(const std::optional<ForceSample>& s) {
  return s ? nlohmann::json{{"t_ns", s->t_ns}, {"force", s->force}} : nlohmann::json();
}

}  // namespace

std::vector<SilentStation> silentStations(const std::vector<console::SilenceWatch::Silent>& silent,
                                          const std::vector<console::SilenceWatch::Stream>& expected) {
  std::vector<SilentStation> out;
  for (const console::SilenceWatch::Stream& stream : expected) {
    if (std::any_of(out.begin(), out.end(),
                    [&](const SilentStation& s) { return s.station == stream.station; }))
      continue;
    SilentStation entry{stream.station, {}, false, 0.0, false, {}};
    std::size_t expected_count = 0;
    for (const auto& e : expected) expected_count += e.station == stream.station ? 1 : 0;
    for (const auto& s : silent) {
      if (s.station != stream.station) continue;
      entry.for_s = entry.streams.empty() ? s.for_s : std::min(entry.for_s, s.for_s);
      entry.ever_heard = entry.ever_heard || s.ever_heard;
      entry.streams.push_back(s.what);
    }
    if (entry.streams.empty()) continue;
    entry.all = entry.streams.size() == expected_count;
    std::string what = "data";
    if (!entry.all) {
      what.clear();
      for (const auto& w : entry.streams) what += (what.empty() ? "" : " or ") + w;
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", entry.for_s);
    entry.text = "no " + what + " from " + entry.station + " for " + seconds + " s" +
                 (entry.ever_heard ? "" : " (not heard since the viewer started)");
    out.push_back(std::move(entry));
  }
  return out;
}

nlohmann::json toJson(const ViewFrame& f) {
  nlohmann::json j = {{"type", "frame"},
                      {"mode", f.mode},
                      {"t", f.t_s},
                      {"duration", f.duration_s},
                      {"playing", f.playing},
                      {"speed", f.speed},
                      {"frame_mono_ns", f.frame_mono_ns}};
  j["master"] = f.master ? jointJson(*f.master) : nlohmann::json();
  j["slave"] = f.slave ? jointJson(*f.slave) : nlohmann::json();
  if (f.command) {
    j["command"] = {{"t_ns", f.command->t_ns},
                    {"seq", f.command->seq},
                    {"p", f.command->p},
                    {"engaged", f.command->engaged}};
  } else {
    j["command"] = nullptr;
  }
  if (f.desired) {
    j["desired"] = {{"desired", f.desired->desired},
                    {"actual", f.desired->actual},
                    {"active_constraint", f.desired->active_constraint}};
  } else {
    j["desired"] = nullptr;
  }
  j["slave_wrench"] = forceJson(f.slave_wrench);
  j["master_force"] = forceJson(f.master_force);
  j["e2e_ns"] = f.e2e_ns ? nlohmann::json(*f.e2e_ns) : nlohmann::json();
  j["lost"] = {{"master", f.lost.master}, {"slave", f.lost.slave}, {"command", f.lost.command}};
  nlohmann::json stations = nlohmann::json::object();
  for (const auto& [name, s] : f.stations) {
    stations[name] = {{"t_ns", s.t_ns},
                      {"state", s.state},
                      {"solver_status", s.solver_status},
                      {"residual", s.residual},
                      {"min_singular_value", s.min_singular_value},
                      {"tracking_error_m", s.tracking_error_m},
                      {"hop_latency_last_ns", s.hop_latency_last_ns},
                      {"source_latency_last_ns", s.source_latency_last_ns},
                      {"received", s.received},
                      {"rejected", s.rejected},
                      {"stale", s.stale},
                      {"dropped", s.dropped},
                      {"unsafe", s.unsafe},
                      {"hold_reason", s.hold_reason},
                      {"message", s.message},
                      {"secured", s.secured ? nlohmann::json(*s.secured) : nlohmann::json()}};
  }
  j["stations"] = stations;
  nlohmann::json silent = nlohmann::json::array();
  for (const SilentStation& s : f.silent) {
    silent.push_back({{"station", s.station},
                      {"streams", s.streams},
                      {"all", s.all},
                      {"for_s", s.for_s},
                      {"ever_heard", s.ever_heard},
                      {"text", s.text}});
  }
  j["silent"] = silent;
  j["rejoins"] = f.rejoins;
  return j;
}

}  // namespace teleop::view
