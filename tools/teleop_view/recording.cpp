#include "recording.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <numeric>

#include "csv_table.hpp"

#include "teleop/config/duration.hpp"

namespace teleop::view {
namespace {

/// Sorts a stream by time (stable: arrival order among equal stamps) and counts seq gaps.
template <class T, class SeqOf>
void finish(std::vector<std::int64_t>& t_ns, std::vector<T>& rows, std::vector<std::uint64_t>& lost, SeqOf seq_of) {
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t_ns[a] < t_ns[b]; });
  std::vector<std::int64_t> sorted_t;
  std::vector<T> sorted_rows;
  for (std::size_t i : order) {
    sorted_t.push_back(t_ns[i]);
    sorted_rows.push_back(rows[i]);
  }
  t_ns.swap(sorted_t);
  rows.swap(sorted_rows);
  lost.assign(rows.size(), 0);
  std::uint64_t gaps = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::uint64_t prev = seq_of(rows[i - 1]), now = seq_of(rows[i]);
    if (now > prev + 1) gaps += now - prev - 1;
    lost[i] = gaps;
  }
}

/// Index of the last entry <= t, or -1.
long lastAtOrBefore(const std::vector<std::int64_t>& t_ns, std::int64_t t) {
  const auto it = std::upper_bound(t_ns.begin(), t_ns.end(), t);
  return static_cast<long>(it - t_ns.begin()) - 1;
}

}  // namespace

Recording::Recording(const std::string& dir, int master_joints, int slave_joints) : dir_(dir) {
  if (!std::filesystem::is_directory(dir)) {
    problems_.push_back(
        "the recording is not a folder (expected a recording folder of teleop-launch, docs/recordings.md)");
    return;
  }
  loadJoints("master_joint_state.csv", master_joints, false, master_);
  loadJoints("slave_joint_state.csv", slave_joints, true, slave_);
  loadCommands("cartesian_command.csv");
  loadStatus("status.csv");
  if (std::filesystem::exists(pathOf("master_desired.csv"))) loadDesired("master_desired.csv");
  loadLatency("latency.csv");
  // Force feedback's streams (recordings before them have neither file).
  if (std::filesystem::exists(pathOf("slave_wrench.csv"))) loadForce("slave_wrench.csv", slave_wrench_);
  if (std::filesystem::exists(pathOf("master_force.csv"))) loadForce("master_force.csv", master_force_);
  std::int64_t first = std::numeric_limits<std::int64_t>::max(), last = std::numeric_limits<std::int64_t>::min();
  for (const auto* t : {&master_.t_ns, &slave_.t_ns}) {
    if (t->empty()) continue;
    first = std::min(first, t->front());
    last = std::max(last, t->back());
  }
  if (first > last) {
    problems_.push_back(
        "the recording has no usable joint-state rows (master_joint_state.csv, slave_joint_state.csv): "
        "nothing to replay");
    first = last = 0;
  }
  start_ns_ = first;
  duration_s_ = config::secondsBetween(first, last);
}

std::string Recording::pathOf(const std::string& name) const {
  return (std::filesystem::path(dir_) / name).string();
}

void Recording::loadJoints(const std::string& file, int joints, bool slave, Stream<JointSample>& out) {
  std::vector<std::string> required = {"t_ns", "seq"};
  for (int j = 1; j <= joints; ++j) required.push_back("q" + std::to_string(j));
  CsvTable table(pathOf(file), required, file);
  if (table.ok() && table.column("q" + std::to_string(joints + 1)) >= 0) {
    problems_.push_back(file + " line 1: header has more than q" + std::to_string(joints) + " (expected " +
                        std::to_string(joints) + " joints, the deployment's robot file)");
  }
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    JointSample s;
    const auto t = table.integer(r, "t_ns");
    const auto seq = table.integer(r, "seq");
    if (!t || !seq) continue;
    bool good = true;
    for (int j = 1; j <= joints && good; ++j) {
      const auto q = table.number(r, "q" + std::to_string(j));
      good = q.has_value();
      if (good) s.q.push_back(*q);
    }
    if (!good) continue;
    s.t_ns = *t;
    s.seq = static_cast<std::uint64_t>(*seq);
    out.t_ns.push_back(s.t_ns);
    out.rows.push_back(s);
  }
  (void)slave;
  problems_.insert(problems_.end(), table.problems().begin(), table.problems().end());
  finish(out.t_ns, out.rows, out.lost, [](const JointSample& s) { return s.seq; });
}

void Recording::loadCommands(const std::string& file) {
  CsvTable table(pathOf(file), {"t_ns", "seq", "x", "y", "z", "engaged"}, file);
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const auto t = table.integer(r, "t_ns");
    const auto seq = table.integer(r, "seq");
    const auto x = table.number(r, "x"), y = table.number(r, "y"), z = table.number(r, "z");
    const auto engaged = table.integer(r, "engaged");
    if (!t || !seq || !x || !y || !z || !engaged) continue;
    CommandSample s{*t, static_cast<std::uint64_t>(*seq), {*x, *y, *z}, *engaged != 0};
    commands_.t_ns.push_back(s.t_ns);
    commands_.rows.push_back(s);
  }
  problems_.insert(problems_.end(), table.problems().begin(), table.problems().end());
  finish(commands_.t_ns, commands_.rows, commands_.lost, [](const CommandSample& s) { return s.seq; });
}

void Recording::loadStatus(const std::string& file) {
  CsvTable table(pathOf(file),
                 {"t_ns", "station", "state", "solver_status", "min_singular_value", "tracking_error_m"},
                 file);
  auto text = [&](std::size_t r, const char* name) {
    const int c = table.column(name);
    return c < 0 ? std::string() : table.text(r, c);
  };
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const auto t = table.integer(r, "t_ns");
    const auto sigma = table.number(r, "min_singular_value");
    const auto tracking = table.number(r, "tracking_error_m");
    if (!t || !sigma || !tracking) continue;
    StationSample s;
    s.t_ns = *t;
    s.state = text(r, "state");
    s.solver_status = text(r, "solver_status");
    s.min_singular_value = *sigma;
    s.tracking_error_m = *tracking;
    // Optional columns (older recordings lack some): 0 when absent or unreadable.
    auto optional_int = [&](const char* name) -> long long {
      if (table.column(name) < 0) return 0;
      const auto v = table.integer(r, name);
      return v ? *v : 0;
    };
    if (table.column("residual") >= 0) s.residual = table.number(r, "residual").value_or(0.0);
    s.hop_latency_last_ns = optional_int("hop_latency_last_ns");
    s.source_latency_last_ns = optional_int("source_latency_last_ns");
    s.received = static_cast<std::uint64_t>(optional_int("received"));
    s.rejected = static_cast<std::uint64_t>(optional_int("rejected"));
    s.stale = static_cast<std::uint64_t>(optional_int("stale"));
    s.dropped = static_cast<std::uint64_t>(optional_int("dropped"));
    s.unsafe = static_cast<std::uint64_t>(optional_int("unsafe"));
    s.hold_reason = text(r, "hold_reason");
    s.message = text(r, "message");
    if (table.column("secured") >= 0) s.secured = text(r, "secured") != "0";
    status_.t_ns.push_back(s.t_ns);
    status_.rows.emplace_back(text(r, "station"), s);
  }
  problems_.insert(problems_.end(), table.problems().begin(), table.problems().end());
  finish(status_.t_ns, status_.rows, status_.lost, [](const auto&) { return std::uint64_t{0}; });
}

void Recording::loadDesired(const std::string& file) {
  CsvTable table(pathOf(file),
                 {"t_ns", "desired_x", "desired_y", "desired_z", "actual_x", "actual_y", "actual_z",
                  "active_constraint"},
                 file);
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const auto t = table.integer(r, "t_ns");
    std::array<std::optional<double>, 6> v{table.number(r, "desired_x"), table.number(r, "desired_y"),
                                           table.number(r, "desired_z"), table.number(r, "actual_x"),
                                           table.number(r, "actual_y"), table.number(r, "actual_z")};
    if (!t || std::any_of(v.begin(), v.end(), [](const auto& x) { return !x; })) continue;
    DesiredSample s{{*v[0], *v[1], *v[2]}, {*v[3], *v[4], *v[5]}, table.text(r, table.column("active_constraint"))};
    desired_.t_ns.push_back(*t);
    desired_.rows.push_back(s);
  }
  problems_.insert(problems_.end(), table.problems().begin(), table.problems().end());
  finish(desired_.t_ns, desired_.rows, desired_.lost, [](const auto&) { return std::uint64_t{0}; });
}

void Recording::loadLatency(const std::string& file) {
  CsvTable table(pathOf(file), {"t_ns", "e2e_ns"}, file);
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const auto t = table.integer(r, "t_ns");
    const auto e2e = table.integer(r, "e2e_ns");
    if (!t || !e2e) continue;
    latency_.t_ns.push_back(*t);
    latency_.rows.push_back(*e2e);
  }
  problems_.insert(problems_.end(), table.problems().begin(), table.problems().end());
  finish(latency_.t_ns, latency_.rows, latency_.lost, [](const auto&) { return std::uint64_t{0}; });
}

void Recording::loadForce(const std::string& file, Stream<ForceSample>& out) {
  CsvTable table(pathOf(file), {"t_ns", "seq", "fx", "fy", "fz"}, file);
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const auto t = table.integer(r, "t_ns");
    const auto seq = table.integer(r, "seq");
    const auto x = table.number(r, "fx"), y = table.number(r, "fy"), z = table.number(r, "fz");
    if (!t || !seq || !x || !y || !z) continue;
    out.t_ns.push_back(*t);
    out.rows.push_back({*t, {*x, *y, *z}});
  }
  problems_.insert(problems_.end(), table.problems().begin(), table.problems().end());
  finish(out.t_ns, out.rows, out.lost, [](const auto&) { return std::uint64_t{0}; });
}

ViewFrame Recording::frameAt(double t_s) const {
  ViewFrame f;
  f.mode = "replay";
  f.t_s = t_s;
  f.duration_s = duration_s_;
  const std::int64_t t = start_ns_ + config::secondsToDuration(t_s).count();
  if (const long i = lastAtOrBefore(master_.t_ns, t); i >= 0) {
    f.master = master_.rows[static_cast<std::size_t>(i)];
    f.lost.master = master_.lost[static_cast<std::size_t>(i)];
  }
  if (const long i = lastAtOrBefore(slave_.t_ns, t); i >= 0) {
    f.slave = slave_.rows[static_cast<std::size_t>(i)];
    f.lost.slave = slave_.lost[static_cast<std::size_t>(i)];
  }
  if (const long i = lastAtOrBefore(commands_.t_ns, t); i >= 0) {
    f.command = commands_.rows[static_cast<std::size_t>(i)];
    f.lost.command = commands_.lost[static_cast<std::size_t>(i)];
  }
  if (const long i = lastAtOrBefore(desired_.t_ns, t); i >= 0) f.desired = desired_.rows[static_cast<std::size_t>(i)];
  if (const long i = lastAtOrBefore(latency_.t_ns, t); i >= 0) f.e2e_ns = latency_.rows[static_cast<std::size_t>(i)];
  if (const long i = lastAtOrBefore(slave_wrench_.t_ns, t); i >= 0)
    f.slave_wrench = slave_wrench_.rows[static_cast<std::size_t>(i)];
  if (const long i = lastAtOrBefore(master_force_.t_ns, t); i >= 0)
    f.master_force = master_force_.rows[static_cast<std::size_t>(i)];
  // Each station's last report at t: status rows are few (10 Hz per station), a scan back is cheap.
  for (long i = lastAtOrBefore(status_.t_ns, t); i >= 0; --i) {
    const auto& [name, s] = status_.rows[static_cast<std::size_t>(i)];
    if (!f.stations.count(name)) f.stations[name] = s;
    if (f.stations.size() >= 3 && t - status_.t_ns[static_cast<std::size_t>(i)] > 2'000'000'000) break;
  }
  return f;
}

nlohmann::json Recording::pathsJson() const {
  auto seconds = [&](std::int64_t t) { return config::secondsBetween(start_ns_, t); };
  nlohmann::json desired = nlohmann::json::array(), actual = nlohmann::json::array(),
                 commanded = nlohmann::json::array();
  for (std::size_t i = 0; i < desired_.rows.size(); ++i) {
    const auto& d = desired_.rows[i];
    desired.push_back({seconds(desired_.t_ns[i]), d.desired[0], d.desired[1], d.desired[2]});
    actual.push_back({seconds(desired_.t_ns[i]), d.actual[0], d.actual[1], d.actual[2]});
  }
  for (std::size_t i = 0; i < commands_.rows.size(); ++i) {
    const auto& c = commands_.rows[i];
    if (c.engaged) commanded.push_back({seconds(commands_.t_ns[i]), c.p[0], c.p[1], c.p[2]});
  }
  return {{"master_desired", desired}, {"master_ik_actual", actual}, {"slave_commanded", commanded}};
}

nlohmann::json Recording::jointsJson() const {
  auto rows = [&](const Stream<JointSample>& s) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      nlohmann::json row = {config::secondsBetween(start_ns_, s.t_ns[i])};
      for (double q : s.rows[i].q) row.push_back(q);
      out.push_back(row);
    }
    return out;
  };
  return {{"master", rows(master_)}, {"slave", rows(slave_)}};
}

}  // namespace teleop::view
