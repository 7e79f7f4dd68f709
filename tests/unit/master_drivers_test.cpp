// Master station drivers: ReplayMasterDriver plays a recorded CSV by time offset (and rejects
// bad files naming file and line); SimMasterDriver moves the WAM's EE along a scenario's
// displacement through the constrained master IK and finishes at the scenario's end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "replay_master_driver.hpp"
#include "sim_master_driver.hpp"
#include "teleop/config/config_error.hpp"
#include "teleop/config/master_ik_config.hpp"
#include "teleop/config/scenario_config.hpp"
#include "teleop/kinematics/forward_kinematics.hpp"
#include "teleop/kinematics/pose_error.hpp"
#include "test_robots.hpp"

namespace teleop::master {
namespace {

const std::string kSourceDir = TELEOP_SOURCE_DIR;
constexpr std::int64_t kMs = 1'000'000;

/// A file in a fresh folder for this test, removed with the object.
class TempFile {
 public:
  explicit TempFile(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = std::filesystem::temp_directory_path() /
              ("teleop_master_drivers_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    path_ = (folder_ / name).string();
  }
  ~TempFile() { std::filesystem::remove_all(folder_); }
  const std::string& path() const { return path_; }
  void write(const std::string& text) const { std::ofstream(path_) << text; }

 private:
  std::filesystem::path folder_;
  std::string path_;
};

std::string header(int joints) {
  std::string h = "t_ns,seq";
  for (int j = 1; j <= joints; ++j) h += ",q" + std::to_string(j);
  return h + "\n";
}

struct Recording {
  std::vector<std::int64_t> t_ns;
  std::vector<kin::JointVector> q;
};

/// A chain of `joints` revolute joints limited to [-2, 2] rad: the replay driver checks each
/// row against its model's limits.
kin::ChainModel chainOf(int joints) {
  std::vector<kin::DhRow> rows;
  std::vector<kin::JointLimits> limits;
  for (int j = 0; j < joints; ++j) {
    rows.push_back({"j" + std::to_string(j + 1), 0.1, 0.0, 0.0, 0.0, j});
    kin::JointLimits limit;
    limit.position_min = -2.0;
    limit.position_max = 2.0;
    limit.velocity_max = 1.0;
    limits.push_back(limit);
  }
  return kin::ChainModel("replay_test", rows, limits);
}

/// A recording as teleop-launch writes one: absolute wall-clock times, irregular spacing.
Recording makeRecording(int rows, int joints, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Recording r;
  std::int64_t t = 1'700'000'000'000'000'000;
  for (int i = 0; i < rows; ++i) {
    t += 5 * kMs + static_cast<std::int64_t>(rng() % (10 * kMs));  // 5..15 ms apart
    kin::JointVector q(joints);
    for (int j = 0; j < joints; ++j) q[j] = u(rng);
    r.t_ns.push_back(t);
    r.q.push_back(q);
  }
  return r;
}

std::string toCsv(const Recording& r, int joints) {
  std::ostringstream out;
  out << header(joints);
  out.precision(17);
  for (size_t i = 0; i < r.t_ns.size(); ++i) {
    out << r.t_ns[i] << ',' << i + 1;
    for (int j = 0; j < joints; ++j) out << ',' << r.q[i][j];
    out << '\n';
  }
  return out.str();
}

/// Index of the row the driver should hold at `elapsed` since start: the last whose offset
/// from the first row is not after it.
size_t rowAt(const Recording& r, std::int64_t elapsed) {
  size_t index = 0;
  for (size_t i = 0; i < r.t_ns.size(); ++i) {
    if (r.t_ns[i] - r.t_ns.front() <= elapsed) index = i;
  }
  return index;
}

TEST(ReplayMasterDriver, HoldsTheFirstRowUntilStarted) {
  const Recording r = makeRecording(50, 7, 1);
  TempFile file("replay.csv");
  file.write(toCsv(r, 7));
  ReplayMasterDriver driver(file.path(), chainOf(7));
  EXPECT_EQ(driver.rowCount(), 50u);
  kin::JointVector q, qdot;
  for (std::int64_t now : {std::int64_t{0}, r.t_ns.front(), r.t_ns.back() + 1000 * kMs}) {
    ASSERT_TRUE(driver.read(now, q, qdot));
    EXPECT_LT((q - r.q.front()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(qdot, kin::JointVector::Zero(7));
    EXPECT_FALSE(driver.finished());
  }
}

TEST(ReplayMasterDriver, PlaysRowsByTheirTimeOffsetAndFinishes) {
  const Recording r = makeRecording(80, 7, 2);
  TempFile file("replay.csv");
  file.write(toCsv(r, 7));
  ReplayMasterDriver driver(file.path(), chainOf(7));
  // Started at an arbitrary wall-clock time, unrelated to the recording's.
  const std::int64_t start = 42'000 * kMs;
  driver.start(start);
  kin::JointVector q, qdot;
  const std::int64_t duration = r.t_ns.back() - r.t_ns.front();
  std::mt19937 rng(3);
  std::int64_t elapsed = 0;
  while (elapsed <= duration + 50 * kMs) {
    ASSERT_TRUE(driver.read(start + elapsed, q, qdot));
    const size_t i = rowAt(r, elapsed);
    ASSERT_LT((q - r.q[i]).cwiseAbs().maxCoeff(), 1e-15) << "elapsed " << elapsed;
    if (i > 0 && i + 1 < r.t_ns.size()) {
      // The velocity of the segment that led to this row (on the last row the arm holds: 0).
      const double dt = static_cast<double>(r.t_ns[i] - r.t_ns[i - 1]) * 1e-9;
      EXPECT_LT((qdot - (r.q[i] - r.q[i - 1]) / dt).cwiseAbs().maxCoeff(), 1e-9);
    }
    EXPECT_EQ(driver.finished(), i + 1 == r.t_ns.size()) << "elapsed " << elapsed;
    elapsed += static_cast<std::int64_t>(rng() % (12 * kMs));  // irregular reads, some repeated
  }
  EXPECT_TRUE(driver.finished());
  // Exactly at a row's offset that row is played.
  ReplayMasterDriver again(file.path(), chainOf(7));
  again.start(0);
  ASSERT_TRUE(again.read(r.t_ns[10] - r.t_ns[0], q, qdot));
  EXPECT_LT((q - r.q[10]).cwiseAbs().maxCoeff(), 1e-15);
  ASSERT_TRUE(again.read(r.t_ns[11] - r.t_ns[0] - 1, q, qdot));
  EXPECT_LT((q - r.q[10]).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(ReplayMasterDriver, HoldingTheLastRowReportsZeroVelocity) {
  // MasterDriver::read() gives the velocities "for this cycle"; once the recording has ended the
  // driver holds the last row, so the arm is still.
  const Recording r = makeRecording(20, 7, 4);
  TempFile file("replay.csv");
  file.write(toCsv(r, 7));
  ReplayMasterDriver driver(file.path(), chainOf(7));
  driver.start(0);
  kin::JointVector q, qdot;
  const std::int64_t end = r.t_ns.back() - r.t_ns.front();
  ASSERT_TRUE(driver.read(end, q, qdot));
  ASSERT_TRUE(driver.finished());
  for (std::int64_t later : {end + 10 * kMs, end + 20 * kMs, end + 1000 * kMs}) {
    ASSERT_TRUE(driver.read(later, q, qdot));
    EXPECT_LT((q - r.q.back()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(qdot, kin::JointVector::Zero(7)) << "held still " << (later - end) / kMs << " ms after the end";
  }
}

TEST(ReplayMasterDriver, SingleRowIsFinishedOnceStarted) {
  TempFile file("one.csv");
  file.write(header(2) + "1000,1,0.5,-0.25\n");
  ReplayMasterDriver driver(file.path(), chainOf(2));
  kin::JointVector q, qdot;
  driver.read(0, q, qdot);
  EXPECT_FALSE(driver.finished());
  driver.start(100);
  driver.read(100, q, qdot);
  EXPECT_TRUE(driver.finished());
  EXPECT_DOUBLE_EQ(q[0], 0.5);
  EXPECT_DOUBLE_EQ(q[1], -0.25);
}

TEST(ReplayMasterDriver, BlankLinesAreSkipped) {
  TempFile file("blank.csv");
  file.write(header(2) + "1000,1,0.1,0.2\n\n2000,2,0.3,0.4\n\n");
  EXPECT_EQ(ReplayMasterDriver(file.path(), chainOf(2)).rowCount(), 2u);
}

struct BadReplay {
  const char* name;
  std::string text;
  std::string expected;  ///< after "<path>"
};

TEST(ReplayMasterDriver, ReadsColumnsByNameSoARecordingReplaysAsItIs) {
  // master_joint_state.csv of a recording: more columns, in the recorder's order.
  TempFile file("recorded.csv");
  file.write(
      "t_ns,seq,source_t_ns,q1,q2,qd1,qd2,writer,arrival_mono_ns\n"
      "1000,1,1000,0.5,-0.25,0,0,01.0f|00.01,5\n"
      "2000,2,2000,0.6,-0.35,0,0,01.0f|00.01,6\n");
  ReplayMasterDriver driver(file.path(), chainOf(2));
  EXPECT_EQ(driver.rowCount(), 2u);
}

TEST(ReplayMasterDriver, RejectsBadFilesNamingFileAndLine) {
  const std::string h = header(3);
  const std::vector<BadReplay> cases = {
      {"joint_count_header", header(2) + "1000,1,0.1,0.2\n",
       ":1: header 't_ns,seq,q1,q2' has no column 'q3'"},
      {"other_header", "time,seq,q1,q2,q3\n1000,1,0,0,0\n",
       ":1: header 'time,seq,q1,q2,q3' has no column 't_ns'"},
      {"empty", "", ":1: empty file"},
      {"header_only", h, ": no samples"},
      {"text_in_joint", h + "1000,1,0.1,0.2,0.3\n2000,2,0.1,abc,0.3\n",
       ":3: q2 'abc' is not a finite decimal number"},
      {"hex_float_joint", h + "1000,1,0x1p-2,0.2,0.3\n", ":2: q1 '0x1p-2' is not a finite decimal number"},
      {"huge_joint", h + "1000,1,0.1,1e308,0.3\n", ":2: q2 = 1e308 rad is outside the joint's limits"},
      {"joint_past_limit", h + "1000,1,0.1,0.2,-2.5\n", ":2: q3 = -2.5 rad is outside the joint's limits"},
      {"negative_seq", h + "1000,-1,0.1,0.2,0.3\n", ":2: seq '-1' is not an integer >= 0"},
      {"negative_time", h + "-1000,1,0.1,0.2,0.3\n", ":2: t_ns '-1000' is not a positive integer"},
      {"plus_sign", h + "1000,1,+0.1,0.2,0.3\n", ":2: q1 '+0.1'"},
      {"nan_joint", h + "1000,1,0.1,nan,0.3\n", ":2: "},
      {"inf_joint", h + "1000,1,0.1,0.2,inf\n", ":2: "},
      {"trailing_garbage", h + "1000,1,0.1,0.2,0.3x\n", ":2: "},
      {"fractional_time", h + "1000.5,1,0.1,0.2,0.3\n", ":2: "},
      {"text_time", h + "soon,1,0.1,0.2,0.3\n", ":2: "},
      {"too_few_fields", h + "1000,1,0.1,0.2\n", ":2: 4 fields (expected 5, as the header)"},
      {"too_many_fields", h + "1000,1,0.1,0.2,0.3,0.4\n", ":2: 6 fields (expected 5, as the header)"},
      {"equal_time", h + "1000,1,0,0,0\n2000,2,0,0,0\n2000,3,0,0,0\n", ":4: time 2000 does not increase"},
      {"time_goes_back", h + "1000,1,0,0,0\n\n900,2,0,0,0\n", ":4: time 900 does not increase"},
  };
  for (const BadReplay& c : cases) {
    TempFile file(std::string(c.name) + ".csv");
    file.write(c.text);
    try {
      ReplayMasterDriver driver(file.path(), chainOf(3));
      ADD_FAILURE() << c.name << ": loaded without error";
    } catch (const ReplayFileError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(file.path(), 0), 0u)
          << c.name << ": message must start with the path: " << message;
      EXPECT_NE(message.find(file.path() + c.expected), std::string::npos)
          << c.name << "\n  got: " << message << "\n  expected to contain: " << file.path() + c.expected;
    }
  }
  // Not a regular file, or a link to one: refused before anything is read (a FIFO or /dev/zero
  // would block or never end).
  for (const std::string& special : {std::string("/dev/zero"), std::string("/dev/null")}) {
    try {
      ReplayMasterDriver driver(special, chainOf(3));
      ADD_FAILURE() << special << " loaded";
    } catch (const ReplayFileError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  {
    TempFile target("target.csv");
    target.write(h + "1000,1,0.1,0.2,0.3\n");
    const std::string link = target.path() + ".link";
    std::filesystem::create_symlink(target.path(), link);
    try {
      ReplayMasterDriver driver(link, chainOf(3));
      ADD_FAILURE() << "a symbolic link loaded";
    } catch (const ReplayFileError& e) {
      EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos) << e.what();
    }
  }
  try {
    ReplayMasterDriver driver("/nonexistent/replay.csv", chainOf(3));
    ADD_FAILURE() << "missing file loaded";
  } catch (const ReplayFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/replay.csv"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// SimMasterDriver

kin::Transform wamEe(const kin::JointVector& q) {
  kin::ChainData data(test::wam().model);
  kin::forwardKinematics(test::wam().model, q, data);
  return data.base_T_ee();
}

ik::MasterIkParams paramsFor(const config::ScenarioConfig& scenario) {
  return config::applyScenario(
      scenario, config::loadMasterIkParams(kSourceDir + "/config/master/wam_constraints.yaml"));
}

/// What a run of the driver did: the largest EE position and orientation errors against
/// start + displacementAt(t), the number of reads until finished(), and how it compared with a
/// MasterIk of the same parameters stepped toward start + displacementAt(k dt) by the test.
struct SimRun {
  double max_position_error = 0.0;
  double max_orientation_error = 0.0;
  double final_position_error = 0.0;
  double max_reference_difference = 0.0;     ///< |q_driver - q_reference|, max over the run [rad]
  double max_reported_error_mismatch = 0.0;  ///< | |FK(q) - desired| - IK's position_error | [m]
  long reads_to_finish = -1;
  bool held_after_finish = true;
};

SimRun runSim(const config::ScenarioConfig& scenario) {
  const auto& wam = test::wam();
  const ik::MasterIkParams params = paramsFor(scenario);
  SimMasterDriver driver(wam.model, wam.initial_q, params, scenario);
  ik::MasterIk reference(wam.model, params);
  EXPECT_TRUE(reference.reset(wam.initial_q));
  kin::JointVector q_reference = wam.initial_q;
  const kin::Transform start = wamEe(wam.initial_q);
  kin::JointVector q, qdot;
  SimRun run;
  // Before start: the initial configuration, still.
  for (int i = 0; i < 3; ++i) {
    driver.read(i * 10 * kMs, q, qdot);
    EXPECT_EQ(q, wam.initial_q);
    EXPECT_EQ(qdot, kin::JointVector::Zero(7));
    EXPECT_FALSE(driver.finished());
  }
  driver.start(0);
  const double dt = scenario.time_step_s;
  const long limit = static_cast<long>(std::ceil(scenario.totalDuration() / dt)) + 10;
  kin::JointVector q_previous = wam.initial_q;
  for (long k = 1; k <= limit && run.reads_to_finish < 0; ++k) {
    EXPECT_FALSE(driver.finished());
    EXPECT_TRUE(driver.read(k * 10 * kMs, q, qdot));
    EXPECT_TRUE(q.allFinite());
    EXPECT_LT((qdot - (q - q_previous) / dt).cwiseAbs().maxCoeff(), 1e-9);
    q_previous = q;
    const kin::Transform ee = wamEe(q);
    const double t = static_cast<double>(k) * dt;
    kin::Transform desired = start;  // orientation held
    desired.translation() += scenario.displacementAt(t);
    const ik::MasterIkResult result = reference.step(desired, dt, q_reference);
    run.max_reference_difference =
        std::max(run.max_reference_difference, (q - q_reference).cwiseAbs().maxCoeff());
    const double position_error = (ee.translation() - desired.translation()).norm();
    run.max_reported_error_mismatch =
        std::max(run.max_reported_error_mismatch, std::abs(position_error - result.position_error));
    const double orientation_error = kin::poseError(start, ee).tail<3>().norm();
    run.max_position_error = std::max(run.max_position_error, position_error);
    run.max_orientation_error = std::max(run.max_orientation_error, orientation_error);
    run.final_position_error = position_error;
    if (driver.finished()) run.reads_to_finish = k;
  }
  // After the end it holds its last configuration, still.
  const kin::JointVector q_end = q;
  for (int i = 0; i < 5; ++i) {
    driver.read((limit + i) * 10 * kMs, q, qdot);
    run.held_after_finish = run.held_after_finish && q == q_end;
  }
  return run;
}

/// Upper bound on the EE lag of the closed loop q_dot = alpha J^T K e: along a straight line at
/// speed v the transpose law settles to an error of about v / (alpha k_p) per unit of J J^T
/// gain; the bound allows 10x that plus the IK's own position tolerance, as corners and the
/// constraint switching add transients.
double lagBound(const config::ScenarioConfig& scenario, const ik::MasterIkParams& p) {
  double v_max = 0.0;
  for (const auto& segment : scenario.trajectory) v_max = std::max(v_max, segment.velocity_base.norm());
  return 10.0 * v_max / (p.alpha * p.position_gain) + p.position_tolerance;
}

TEST(SimMasterDriver, FollowsAMultiSegmentTrajectoryAndFinishesAtItsEnd) {
  config::ScenarioConfig scenario;
  scenario.name = "box";
  scenario.time_step_s = 0.01;
  scenario.start_delay_s = 0.3;
  scenario.settle_s = 0.5;
  scenario.constraint = ik::MasterConstraint::kJointVolume;
  scenario.trajectory = {{Eigen::Vector3d(0.04, 0.0, 0.0), 1.0},
                         {Eigen::Vector3d(0.0, 0.03, 0.02), 1.0},
                         {Eigen::Vector3d(-0.04, -0.03, -0.02), 1.0}};  // back to the start
  const SimRun run = runSim(scenario);
  EXPECT_LT(run.max_reference_difference, 1e-12);
  const double bound = lagBound(scenario, paramsFor(scenario));
  EXPECT_LT(run.max_position_error, bound);
  EXPECT_LT(run.max_orientation_error, 0.01);
  EXPECT_LT(run.final_position_error, paramsFor(scenario).position_tolerance);  // settled at the start point
  // One read per time step: finished on the first read at or after totalDuration.
  const double steps = scenario.totalDuration() / scenario.time_step_s;  // 38
  EXPECT_GE(run.reads_to_finish, static_cast<long>(std::floor(steps - 1e-6)));
  EXPECT_LE(run.reads_to_finish, static_cast<long>(std::ceil(steps + 1e-6)));
  EXPECT_GE(static_cast<double>(run.reads_to_finish) * scenario.time_step_s, scenario.totalDuration() - 1e-9);
  EXPECT_TRUE(run.held_after_finish);
}

/// A scenario of one straight segment (displacement [m] in the base frame over duration_s),
/// 0.1 s before and after it.
config::ScenarioConfig oneSegment(const std::string& name, const Eigen::Vector3d& displacement, double duration_s) {
  config::ScenarioConfig scenario;
  scenario.name = name;
  scenario.start_delay_s = 0.1;
  scenario.settle_s = 0.1;
  scenario.trajectory = {{displacement, duration_s}};
  return scenario;
}

/// A SimMasterDriver on the WAM from its initial pose, started at t = 0 and read every 10 ms.
struct StartedSim {
  explicit StartedSim(const config::ScenarioConfig& scenario)
      : driver(test::wam().model, test::wam().initial_q, paramsFor(scenario), scenario) {
    driver.start(0);
  }
  /// Reads until finished() (at most 1000 reads), handing each q to on_read.
  template <class OnRead>
  void readToTheEnd(OnRead on_read) {
    while (!driver.finished() && reads < 1000) {
      driver.read(++reads * 10 * kMs, q, qdot);
      on_read(q);
    }
  }

  SimMasterDriver driver;
  kin::JointVector q, qdot;
  long reads = 0;
};

TEST(SimMasterDriver, HoldingAfterTheEndReportsZeroVelocity) {
  // MasterDriver::read() gives the velocities "for this cycle"; after the scenario's end the
  // driver no longer steps, so the arm is still.
  const config::ScenarioConfig scenario = oneSegment("short", Eigen::Vector3d(0.0, 0.05, 0.0), 0.3);
  StartedSim sim(scenario);
  sim.readToTheEnd([](const kin::JointVector&) {});
  ASSERT_TRUE(sim.driver.finished());
  const kin::JointVector q_end = sim.q;
  for (int i = 1; i <= 3; ++i) {
    sim.driver.read((sim.reads + i) * 10 * kMs, sim.q, sim.qdot);
    EXPECT_EQ(sim.q, q_end);
    EXPECT_EQ(sim.qdot, kin::JointVector::Zero(7)) << "read " << i << " after the end";
  }
}

TEST(SimMasterDriver, EveryShippedScenarioDrivesTheIkAlongItsDisplacement) {
  // The chapter 6 scenarios are not all trackable (docs/ik_master.md: a constraint or the
  // initial pose's singularity leaves the EE behind by design), so the check is that the EE is
  // where the IK puts it when asked for start + displacementAt(t): the driver's joints are those
  // of a MasterIk stepped by the test, and the EE's distance from the scenario's position is the
  // error that IK reports.
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kSourceDir + "/config/scenarios")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    const config::ScenarioConfig scenario = config::loadScenario(file.string());
    const SimRun run = runSim(scenario);
    EXPECT_LT(run.max_reference_difference, 1e-12) << scenario.name;
    EXPECT_LT(run.max_reported_error_mismatch, 1e-9) << scenario.name;
    EXPECT_GT(run.reads_to_finish, 0) << scenario.name;
    EXPECT_NEAR(static_cast<double>(run.reads_to_finish) * scenario.time_step_s, scenario.totalDuration(),
                scenario.time_step_s + 1e-9)
        << scenario.name;
    EXPECT_TRUE(run.held_after_finish) << scenario.name;
  }
}

TEST(SimMasterDriver, WritesItsLogAfterTheRun) {
  const config::ScenarioConfig scenario = oneSegment("line", Eigen::Vector3d(0.0, 0.0, 0.05), 0.5);
  StartedSim sim(scenario);
  std::vector<Eigen::Vector3d> actual;
  sim.readToTheEnd([&](const kin::JointVector& q) { actual.push_back(wamEe(q).translation()); });
  TempFile file("log.csv");
  sim.driver.writeLog(file.path());
  std::ifstream in(file.path());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("t_ns,desired_x,desired_y,desired_z,actual_x,actual_y,actual_z,", 0), 0u) << line;
  const Eigen::Vector3d start = wamEe(test::wam().initial_q).translation();
  size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    std::vector<std::string> values;
    while (std::getline(fields, field, ',')) values.push_back(field);
    ASSERT_GE(values.size(), 7u);
    ASSERT_LT(rows, actual.size());
    EXPECT_EQ(std::stoll(values[0]), static_cast<long long>(rows + 1) * 10 * kMs);
    const Eigen::Vector3d desired(std::stod(values[1]), std::stod(values[2]), std::stod(values[3]));
    const Eigen::Vector3d logged(std::stod(values[4]), std::stod(values[5]), std::stod(values[6]));
    const double t = static_cast<double>(rows + 1) * scenario.time_step_s;
    EXPECT_LT((desired - (start + scenario.displacementAt(t))).norm(), 1e-8);
    EXPECT_LT((logged - actual[rows]).norm(), 1e-8);
    ++rows;
  }
  EXPECT_EQ(rows, actual.size());
}

}  // namespace
}  // namespace teleop::master
