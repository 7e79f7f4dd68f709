#include "bound_warnings.hpp"

#include <cstdio>

#include "teleop/config/duration.hpp"

namespace teleop::slave {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// An upper bound (larger is looser), or a lower one (smaller is looser, e.g. a fault window).
void check(std::vector<std::string>& out, const std::string& key, double value, double fallback,
           const char* unit, bool larger_is_looser = true) {
  const double ratio = larger_is_looser ? value / fallback : fallback / value;
  if (!(ratio > kLooseBoundFactor)) return;
  out.push_back("slave_station." + key + " = " + number(value) + " " + unit + " is " + number(ratio) +
                "x looser than its default " + number(fallback) + " " + unit + " (warned above " +
                number(kLooseBoundFactor) + "x; docs/safety.md)");
}

}  // namespace

std::vector<std::string> looseBoundWarnings(const config::SlaveStationConfig& c) {
  using config::toSeconds;
  const config::SlaveStationConfig d;
  std::vector<std::string> out;
  check(out, "max_ee_speed_m_s", c.max_ee_speed_m_s, d.max_ee_speed_m_s, "m/s");
  check(out, "max_ee_angular_speed_rad_s", c.max_ee_angular_speed_rad_s, d.max_ee_angular_speed_rad_s,
        "rad/s");
  check(out, "ee_burst_s", toSeconds(c.ee_burst), toSeconds(d.ee_burst), "s");
  check(out, "max_tracking_error_m", c.max_tracking_error_m, d.max_tracking_error_m, "m");
  check(out, "max_resume_jump_m", c.max_resume_jump_m, d.max_resume_jump_m, "m");
  check(out, "max_resume_angle_rad", c.max_resume_angle_rad, d.max_resume_angle_rad, "rad");
  check(out, "command_timeout_s", toSeconds(c.command_timeout), toSeconds(d.command_timeout), "s");
  check(out, "max_command_age_s", toSeconds(c.max_command_age), toSeconds(d.max_command_age), "s");
  check(out, "max_clock_skew_s", toSeconds(c.max_clock_skew), toSeconds(d.max_clock_skew), "s");
  check(out, "max_joint_divergence_rad", c.max_joint_divergence_rad, d.max_joint_divergence_rad, "rad");
  check(out, "divergence_fault_s", toSeconds(c.divergence_fault_time), toSeconds(d.divergence_fault_time),
        "s");
  check(out, "breach_fault_count", c.breach_fault_count, d.breach_fault_count, "breaches");
  check(out, "breach_fault_window_s", toSeconds(c.breach_fault_window), toSeconds(d.breach_fault_window), "s",
        false);
  // The workspace box: looser when it is wider on an axis.
  const char* const axes[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    check(out, std::string("workspace_min_m..workspace_max_m (") + axes[i] + " width)",
          c.workspace_max_m[i] - c.workspace_min_m[i], d.workspace_max_m[i] - d.workspace_min_m[i], "m");
  }
  return out;
}

}  // namespace teleop::slave
