#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "hostile_participant.hpp"
#include "teleop/config/robot_config.hpp"

namespace teleop::hostile {

/// Knobs of the attacks (teleop-hostile --help lists them per subcommand). Units: m, deg, s, Hz.
struct AttackOptions {
  double distance_m = 0.3;                   ///< far-target, future, writer-restart: target offset
  Eigen::Vector3d direction{0.0, 0.0, 1.0};  ///< of the offset, slave base frame (normalised)
  double angle_deg = 150.0;                  ///< rotated-target: about `direction` at the slave EE
  double duration_s = 1.5;                   ///< streamed attacks: how long
  double rate_hz = 100.0;                    ///< streamed attacks: samples per second
  std::uint64_t count = 100000;              ///< flood: commands; forged-status: reports
  std::uint64_t seq_start = 1;               ///< first sequence number of a stream attack
  double lead_m = 0.004;                     ///< flood: target ahead of the slave's live EE
  std::vector<double> scales{1e9, 1e300, 0.0, -1.0, std::numeric_limits<double>::quiet_NaN()};
  double interval_s = 0.5;                ///< scale-extremes: between two values
  std::string storm = "other-station";    ///< estop-storm: other-station | scale | engage
  std::string station = "slave";          ///< forged-status: the station impersonated
  double offset_deg = 20.0;               ///< second-master: added to the master's joint 1
  std::string lockout_topic = "command";  ///< lockout: command | master
  double future_s = 3600.0;               ///< future: how far ahead the samples are dated
  double wait_readers_s = 10.0;           ///< discovery wait before the attack
  double amplitude_m = 0.00125;           ///< alternate: +- this about the slave EE
  double resume_m = 0.0045;               ///< hold-resume: the resume target's offset from the EE
  double burst_m = 0.02475;               ///< hold-resume: the step after the resume
  double breach_m = 1.0;                  ///< hold-resume: the step that breaks a bound (the slave holds)
  double speed_m_s = 0.2;                 ///< drift: target speed
  std::string replay_file;                ///< replay: a recording's cartesian_command.csv
  bool restamp = false;                   ///< replay: stamp the samples now instead of as recorded
  double force_n = 100.0;                 ///< forged-force: the force written [N]
  std::string force_stream = "both";      ///< forged-force: master | slave | both
};

/// Each attack of issue 9 against a running system. Each prints JSON lines (report()) with its
/// writers' GUIDs and the times of what it did, and returns the process exit code: 0 done, 1 when
/// it could not attack (no slave joint state, no reader matched).
int farTarget(HostileParticipant& p, const AttackOptions& o);
int rotatedTarget(HostileParticipant& p, const AttackOptions& o);
int commandFlood(HostileParticipant& p, const AttackOptions& o);
int scaleExtremes(HostileParticipant& p, const AttackOptions& o);
int estopStorm(HostileParticipant& p, const AttackOptions& o);
int forgedStatus(HostileParticipant& p, const AttackOptions& o);
int secondMaster(HostileParticipant& p, const AttackOptions& o, const config::RobotConfig& master_robot);
int lockout(HostileParticipant& p, const AttackOptions& o, const config::RobotConfig& master_robot);
int futureTimestamps(HostileParticipant& p, const AttackOptions& o);
int writerRestart(HostileParticipant& p, const AttackOptions& o);
int nanTarget(HostileParticipant& p, const AttackOptions& o);

// Attacks by a peer that holds valid credentials (issue 20, item 8): each writes commands a
// buggy or misconfigured mapper could write, every sample inside the stream checks.
/// Targets alternating +- amplitude_m about the slave EE along `direction`, every sample.
int alternate(HostileParticipant& p, const AttackOptions& o);
/// Repeats: a resume target resume_m from the EE, a step of burst_m, a step of breach_m (the
/// slave holds), then a resume from where it holds again, and so on.
int holdResume(HostileParticipant& p, const AttackOptions& o);
/// A target moving away from the EE at speed_m_s (each step inside every bound) for duration_s.
int drift(HostileParticipant& p, const AttackOptions& o);
/// The samples of a recording's cartesian_command.csv, at their recorded spacing, with their
/// recorded stamps (or, with restamp, stamped now).
int replay(HostileParticipant& p, const AttackOptions& o);
/// An ENGAGE to every station, then the process ends at once (SIGKILL to itself): a console
/// that disappears mid-engage, its writer never unmatched.
int engageAndVanish(HostileParticipant& p, const AttackOptions& o);
/// Another slave-role identity posing as the slave: slave JointStates (station_id "slave") of an
/// arm offset_deg away on joint 1 from the robot file's initial pose, and Status "holding" named
/// "slave" (in the partition its own permissions allow, `status_partition`), for duration_s.
int fakeSlave(HostileParticipant& p, const AttackOptions& o, const config::RobotConfig& slave_robot,
              const std::string& status_partition);
/// Force feedback's streams forged from a second writer (docs/bilateral.md): on master/force a
/// force of force_n along `direction` for the operator's hand, on slave/wrench the same as the
/// slave's contact, freshly stamped, with an input energy that would let any passivity controller
/// pass it, at rate_hz for duration_s (force_stream: master, slave or both).
int forgedForce(HostileParticipant& p, const AttackOptions& o);

}  // namespace teleop::hostile
