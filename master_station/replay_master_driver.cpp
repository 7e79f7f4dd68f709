#include "replay_master_driver.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

#include "teleop/time/duration.hpp"

namespace teleop::master {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  return fields;
}

// Plain decimal numbers only: from_chars takes no hex float, no leading '+' or spaces; inf and
// nan parse but are not finite.
bool parseDouble(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value, std::chars_format::general);
  return error == std::errc() && at == end && std::isfinite(value);
}

template <class Integer>
bool parseInteger(const std::string& text, Integer& value) {
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && at == end;
}

// The file, whole, if it is a regular file (not followed if it is a link) of at most max_bytes.
std::string readRegularFile(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    throw ReplayFileError(path + ": cannot open replay file: " +
                          (error == ELOOP ? std::string("it is a symbolic link (give the file itself)")
                                          : std::string(std::strerror(error))));
  }
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    throw ReplayFileError(path + ": not a regular file (expected a CSV recording)");
  }
  if (static_cast<std::size_t>(info.st_size) > max_bytes) {
    ::close(fd);
    throw ReplayFileError(path + ": " + std::to_string(info.st_size) + " bytes (at most " +
                          std::to_string(max_bytes) + ")");
  }
  std::string text(static_cast<std::size_t>(info.st_size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n <= 0) break;  // shorter than it said (truncated meanwhile): what is there
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(done);
  return text;
}

}  // namespace

ReplayMasterDriver::ReplayMasterDriver(const std::string& path, const kin::ChainModel& model) {
  const int joint_count = model.jointCount();
  std::istringstream in(readRegularFile(path, kMaxBytes));
  // Columns by name: a recording's master_joint_state.csv (which has more columns: writer,
  // arrival time, velocities) replays as it is.
  std::vector<std::string> wanted = {"t_ns", "seq"};
  for (int j = 1; j <= joint_count; ++j) wanted.push_back("q" + std::to_string(j));
  std::string line;
  int line_number = 1;
  if (!std::getline(in, line))
    throw ReplayFileError(path + ":1: empty file (expected a header with t_ns,seq,q1..)");
  const std::vector<std::string> header = splitCsv(line);
  std::vector<std::size_t> column(wanted.size());
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    std::size_t i = 0;
    while (i < header.size() && header[i] != wanted[k]) ++i;
    if (i == header.size()) {
      throw ReplayFileError(path + ":1: header '" + line.substr(0, 200) + "' has no column '" + wanted[k] +
                            "' (expected t_ns, seq, q1..q" + std::to_string(joint_count) + ")");
    }
    column[k] = i;
  }
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (line.size() > kMaxLineBytes)
      throw ReplayFileError(where + "line longer than " + std::to_string(kMaxLineBytes) + " bytes");
    if (times_ns_.size() == kMaxRows)
      throw ReplayFileError(where + "more than " + std::to_string(kMaxRows) + " rows");
    const std::vector<std::string> fields = splitCsv(line);
    if (fields.size() != header.size()) {
      throw ReplayFileError(where + std::to_string(fields.size()) + " fields (expected " +
                            std::to_string(header.size()) + ", as the header)");
    }
    std::int64_t t_ns = 0;
    std::uint64_t seq = 0;
    kin::JointVector q(joint_count);
    if (!parseInteger(fields[column[0]], t_ns) || t_ns <= 0) {
      throw ReplayFileError(where + "t_ns '" + fields[column[0]] + "' is not a positive integer [ns]");
    }
    if (!parseInteger(fields[column[1]], seq)) {
      throw ReplayFileError(where + "seq '" + fields[column[1]] + "' is not an integer >= 0");
    }
    for (int j = 0; j < joint_count; ++j) {
      const std::string& text = fields[column[static_cast<size_t>(j + 2)]];
      if (!parseDouble(text, q[j])) {
        throw ReplayFileError(where + "q" + std::to_string(j + 1) + " '" + text +
                              "' is not a finite decimal number [rad]");
      }
      if (!(q[j] >= model.positionMin()[j] && q[j] <= model.positionMax()[j])) {
        throw ReplayFileError(
            where + "q" + std::to_string(j + 1) + " = " + text + " rad is outside the joint's limits [" +
            std::to_string(model.positionMin()[j]) + ", " + std::to_string(model.positionMax()[j]) + "] rad");
      }
    }
    if (!times_ns_.empty() && t_ns <= times_ns_.back()) {
      throw ReplayFileError(where + "time " + std::to_string(t_ns) + " does not increase");
    }
    times_ns_.push_back(t_ns);
    positions_.push_back(q);
  }
  if (times_ns_.empty()) throw ReplayFileError(path + ": no samples");
}

void ReplayMasterDriver::start(std::int64_t now_ns) {
  start_ns_ = now_ns;
  started_ = true;
}

bool ReplayMasterDriver::read(std::int64_t now_ns, kin::JointVector& q, kin::JointVector& qdot) {
  if (started_) {
    const std::int64_t elapsed = now_ns - start_ns_;
    while (index_ + 1 < times_ns_.size() && times_ns_[index_ + 1] - times_ns_.front() <= elapsed) ++index_;
    finished_ = index_ + 1 == times_ns_.size();
  }
  q = positions_[index_];
  if (index_ > 0 && started_ && !finished_) {
    const double dt = time::secondsBetween(times_ns_[index_ - 1], times_ns_[index_]);
    qdot = (positions_[index_] - positions_[index_ - 1]) / dt;
  } else {
    qdot = kin::JointVector::Zero(q.size());
  }
  return true;
}

}  // namespace teleop::master
