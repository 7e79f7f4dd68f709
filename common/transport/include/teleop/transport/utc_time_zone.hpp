#pragma once

namespace teleop::transport {

/// Makes this process's local time zone UTC (TZ=UTC, then tzset), once per process; later calls
/// do nothing. Called before Fast DDS reads DDS Security permissions (addSecurityProperties,
/// checkCredentials).
///
/// Why: DDS Security permissions give their <validity> dates in UTC (make_pki.sh writes them so),
/// but Fast DDS 2.9.1 reads them with std::get_time and std::mktime (PermissionsParser.cpp), that
/// is in the host's local time zone, at participant creation and again for every remote peer's
/// permissions. West of UTC a fresh PKI is then "not valid yet" for |offset| hours; east of UTC
/// permissions expire up to 14 h early. With the process in UTC, mktime reads the dates as UTC on
/// every host. The stations' logs show UTC clock times as a consequence (process::initLogging
/// calls this first). Not thread-safe (setenv): call before other threads read the
/// environment, i.e. at start-up, before the first participant.
void useUtcTimeZone();

}  // namespace teleop::transport
