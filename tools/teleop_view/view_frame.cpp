#include "view_frame.hpp"

namespace teleop::view {
namespace {

nlohmann::json jointJson(const JointSample& s) {
  return {{"t_ns", s.t_ns}, {"source_t_ns", s.source_t_ns}, {"seq", s.seq}, {"q", s.q}};
}

}  // namespace

nlohmann::json toJson(const ViewFrame& f) {
  nlohmann::json j = {{"type", "frame"},        {"mode", f.mode},       {"t", f.t_s},
                      {"duration", f.duration_s}, {"playing", f.playing}, {"speed", f.speed},
                      {"frame_mono_ns", f.frame_mono_ns}};
  j["master"] = f.master ? jointJson(*f.master) : nlohmann::json();
  j["slave"] = f.slave ? jointJson(*f.slave) : nlohmann::json();
  if (f.command) {
    j["command"] = {{"t_ns", f.command->t_ns}, {"seq", f.command->seq}, {"p", f.command->p},
                    {"engaged", f.command->engaged}};
  } else {
    j["command"] = nullptr;
  }
  if (f.desired) {
    j["desired"] = {{"desired", f.desired->desired}, {"actual", f.desired->actual},
                    {"active_constraint", f.desired->active_constraint}};
  } else {
    j["desired"] = nullptr;
  }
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
  return j;
}

}  // namespace teleop::view
