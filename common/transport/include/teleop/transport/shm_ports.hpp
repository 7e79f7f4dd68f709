#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace teleop::transport::shm {

/// Restart-safe shared-memory ports (docs/restart_recovery.md).
///
/// Fast DDS 2.9's shared-memory transport gives every participant two listening ports, named by
/// the RTPS unicast port numbers of its participant id p in domain d: metatraffic 7410 + 250 d +
/// 2 p and user data 7411 + 250 d + 2 p. Each is a segment /dev/shm/fastrtps_port<N>, a lock file
/// fastrtps_port<N>_el that the listening process holds with flock(), and a named mutex
/// sem.fastrtps_port<N>_mutex. A writer opens a remote port once and keeps it by number for the
/// life of its process. When the listening process is killed, its lock file stays (unlocked);
/// a new participant that opens the same number removes the old segment and creates a new one,
/// but the writers keep pushing into the old one until their shared-memory watchdog marks it
/// dead: 2 to 4 s later when the killed listener was waiting, never when it was processing a
/// message (2.9 checks only waiting listeners). Until then the new participant hears nothing
/// from them, discovery included.
///
/// A participant therefore takes a participant id whose ports no crashed process left and no
/// live process still maps after removal: its ports are new to every writer.

/// RTPS default port mapping (PB 7400, DG 250, PG 2, d1 10, d3 11).
constexpr int kPortBase = 7400;
constexpr int kDomainGain = 250;
constexpr int kParticipantGain = 2;
constexpr int kMetatrafficUnicastOffset = 10;
constexpr int kUserUnicastOffset = 11;
/// Largest participant id whose unicast ports stay inside its domain's 250 ports.
constexpr int kMaxParticipantId = (kDomainGain - kUserUnicastOffset - 1) / kParticipantGain;

int metatrafficUnicastPort(std::uint32_t domain_id, int participant_id);
int userUnicastPort(std::uint32_t domain_id, int participant_id);
/// The port number N of a port file name (fastrtps_port<N>, fastrtps_port<N>_el,
/// sem.fastrtps_port<N>_mutex), or -1 for any other name.
int portOfFile(const std::string& name);

/// What /dev/shm and the processes say about one shared-memory port.
struct PortState {
  bool segment = false;         ///< fastrtps_port<N> exists
  bool lock_file = false;       ///< fastrtps_port<N>_el exists
  bool mutex = false;           ///< sem.fastrtps_port<N>_mutex exists
  bool owner_alive = false;     ///< some process holds a lock on the lock file (/proc/locks)
  bool mapped = false;          ///< some process maps one of its files
  bool mapped_deleted = false;  ///< some process maps a removed segment of this number
  /// A crashed listener's port: its lock file without a live owner.
  bool abandoned() const { return lock_file && !owner_alive; }
  /// Safe for a new listener: no listener, live or dead, ever owned the segment that writers
  /// hold (no lock file), and no writer holds a removed segment of this number.
  bool freshForListener() const { return !lock_file && !mapped_deleted; }
};

/// The port files of domain `domain_id` in `shm_dir`, with their owners and mappings as the
/// processes in `proc_dir` show them (every /proc/PID/maps and /proc/locks). Ports with no file
/// and no mapping are absent.
std::map<int, PortState> scanDomainPorts(std::uint32_t domain_id, const std::string& shm_dir = "/dev/shm",
                                         const std::string& proc_dir = "/proc");

/// Removes the files of the abandoned ports in `ports` (scanDomainPorts) that no process maps
/// (no writer holds them, so their numbers become fresh) and drops those ports from `ports`.
/// Returns the number of files removed.
int removeAbandonedPorts(std::map<int, PortState>& ports, const std::string& shm_dir = "/dev/shm");

/// The lowest participant id in 0..kMaxParticipantId that is not in `taken` and whose two
/// unicast ports are freshForListener(); nullopt when there is none.
std::optional<int> restartSafeParticipantId(std::uint32_t domain_id, const std::map<int, PortState>& ports,
                                            const std::set<int>& taken);

/// Serialises the choice of participant ids of one domain between the processes of this host
/// that use it (flock on shm_dir/teleop_participant_ids_d<DOMAIN>.lock), from the scan until the
/// participant has opened its ports. Waits up to timeout_ms, then goes on without it (the ports
/// are then checked by Fast DDS alone, as without this class).
class ParticipantIdLock {
 public:
  explicit ParticipantIdLock(std::uint32_t domain_id, const std::string& shm_dir = "/dev/shm", int timeout_ms = 5000);
  ~ParticipantIdLock();
  ParticipantIdLock(const ParticipantIdLock&) = delete;
  ParticipantIdLock& operator=(const ParticipantIdLock&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace teleop::transport::shm
