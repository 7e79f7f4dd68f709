// teleop-bilateral-wall: contact with a stiff wall through the bilateral loop model at several
// round-trip delays, with the time-domain passivity controllers off and on (docs/bilateral.md).
// Prints a markdown table; --csv-dir writes each run's time series, --json the summary.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "wall_loop.hpp"

namespace {

/// A run's verdict from its slave position: the contact's swing dies out, stays or grows.
const char* verdict(const teleop::bench::WallLoopResult& r) {
  if (!r.contact) return "no contact";
  // Settled: on the wall (the operator feels it), or with the slave drifted off it (no force).
  if (r.last_swing < 0.2e-3) return std::abs(r.final_operator_force) > 0.1 ? "settled on the wall" : "settled, wall lost (drift)";
  if (r.last_swing > 1.1 * r.first_swing) return "oscillation grows";
  return r.last_swing < 0.5 * r.first_swing ? "oscillation dies out" : "sustained oscillation";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"teleop-bilateral-wall: a stiff wall touched through the bilateral loop model (docs/bilateral.md)"};
  std::vector<double> delays_ms{0.0, 20.0, 100.0, 200.0};
  teleop::bench::WallLoopParams params;
  std::string csv_dir, json_file;
  app.add_option("--delays-ms", delays_ms, "round-trip delays [ms]")->capture_default_str()->check(CLI::Range(0.0, 2000.0));
  app.add_option("--wall-stiffness", params.wall_stiffness, "[N/m]")->capture_default_str()->check(CLI::Range(1.0, 1e7));
  app.add_option("--duration", params.duration_s, "[s] each run")->capture_default_str()->check(CLI::Range(1.0, 600.0));
  app.add_option("--max-force", params.limits.max_force, "[N] the operator force bound")->capture_default_str()->check(CLI::Range(0.1, 1e4));
  app.add_option("--max-force-rate", params.limits.max_rate, "[N/s] its rate bound")->capture_default_str()->check(CLI::Range(0.1, 1e7));
  app.add_option("--csv-dir", csv_dir, "write <dir>/wall_<delay>ms_<off|on>.csv (t, master_x, slave_x, forces, channel energy)");
  app.add_option("--json", json_file, "write the summary as JSON");
  CLI11_PARSE(app, argc, argv);

  nlohmann::json summary = nlohmann::json::array();
  std::printf("| round trip [ms] | passivity | deepest penetration [mm] | largest operator force [N] | swing 1 s after contact [mm] | swing in the last 1 s [mm] | lowest channel energy [J] | dissipated [J] | master - slave at the end [mm] | operator force at the end [N] | force tracking RMS [N] | verdict |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  try {
    for (double delay_ms : delays_ms) {
      for (bool passivity : {false, true}) {
        teleop::bench::WallLoopParams p = params;
        p.round_trip_delay_s = delay_ms * 1e-3;
        p.passivity = passivity;
        const teleop::bench::WallLoopResult r = teleop::bench::runWallLoop(p);
        std::printf("| %g | %s | %.2f | %.2f | %.2f | %.2f | %.4f | %.4f | %.2f | %.2f | %.2f | %s |\n", delay_ms,
                    passivity ? "on" : "off", r.max_penetration * 1e3, r.max_master_force, r.first_swing * 1e3,
                    r.last_swing * 1e3, r.min_channel_energy, r.dissipated, r.final_drift * 1e3,
                    r.final_operator_force, r.force_tracking_rms, verdict(r));
        summary.push_back({{"round_trip_ms", delay_ms},
                           {"passivity", passivity},
                           {"max_penetration_m", r.max_penetration},
                           {"max_operator_force_n", r.max_master_force},
                           {"first_swing_m", r.first_swing},
                           {"last_swing_m", r.last_swing},
                           {"min_channel_energy_j", r.min_channel_energy},
                           {"dissipated_j", r.dissipated},
                           {"final_drift_m", r.final_drift},
                           {"final_operator_force_n", r.final_operator_force},
                           {"force_tracking_rms_n", r.force_tracking_rms},
                           {"verdict", verdict(r)}});
        if (!csv_dir.empty()) {
          const std::string path = csv_dir + "/wall_" + std::to_string(static_cast<int>(delay_ms)) + "ms_" +
                                   (passivity ? "on" : "off") + ".csv";
          std::ofstream out(path);
          if (!out) throw std::runtime_error(path + ": cannot write (does the folder exist?)");
          out << "t_s,master_x_m,slave_x_m,slave_force_n,operator_force_n,channel_energy_j\n";
          for (std::size_t k = 0; k < r.t.size(); ++k)
            out << r.t[k] << ',' << r.master_x[k] << ',' << r.slave_x[k] << ',' << r.slave_force[k] << ','
                << r.master_force[k] << ',' << r.channel_energy[k] << '\n';
        }
      }
    }
    if (!json_file.empty()) {
      std::ofstream out(json_file);
      if (!out) throw std::runtime_error(json_file + ": cannot write");
      out << summary.dump(1) << '\n';
    }
  } catch (const std::exception& e) {
    std::cerr << "teleop-bilateral-wall: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
