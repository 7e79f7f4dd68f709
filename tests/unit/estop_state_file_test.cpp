// EstopStateFile fails closed: anything at the e-stop path, or any error examining it, reads as
// "e-stopped"; nothing planted there or at the temporary name is followed; the state directory
// is 0700 and this user's.
#include "teleop/station/estop_state_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace teleop::station {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  std::string path;
  TempDir()
      : path((fs::temp_directory_path() / ("estop_state_file_test_" + std::to_string(::getpid()))).string()) {
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

constexpr std::int64_t kFallback = 1234567890;

TEST(EstopStateFile, NothingAtThePathIsNotEstoppedAndARecordRoundTrips) {
  TempDir dir;
  EstopStateFile file(dir.path, "slave");
  std::string problem = "stale";
  EXPECT_FALSE(file.read(kFallback, problem).has_value());
  EstopRecord record;
  record.latched_at_ns = 1766352000123456789;
  record.writer = std::array<std::uint8_t, 16>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 0, 1, 3};
  record.sequence = 42;
  ASSERT_TRUE(file.write(record));
  struct stat info {};
  ASSERT_EQ(::lstat(file.path().c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
  const auto read = file.read(kFallback, problem);
  ASSERT_TRUE(read.has_value());
  EXPECT_TRUE(problem.empty()) << problem;
  EXPECT_EQ(read->latched_at_ns, record.latched_at_ns);
  ASSERT_TRUE(read->writer.has_value());
  EXPECT_EQ(*read->writer, *record.writer);
  EXPECT_EQ(read->sequence, 42u);
  EXPECT_TRUE(file.remove());
  EXPECT_FALSE(file.read(kFallback, problem).has_value());
}

TEST(EstopStateFile, ADanglingSymbolicLinkIsEstopped) {
  TempDir dir;
  EstopStateFile file(dir.path, "slave");
  fs::create_symlink(dir.path + "/nowhere", file.path());
  std::string problem;
  const auto read = file.read(kFallback, problem);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->latched_at_ns, kFallback);
  EXPECT_FALSE(read->writer.has_value());
  EXPECT_NE(problem.find("symbolic link"), std::string::npos) << problem;
  // A RESET removes the link itself.
  EXPECT_TRUE(file.remove());
  EXPECT_FALSE(fs::is_symlink(file.path()));
}

TEST(EstopStateFile, ALinkToAValidRecordIsNotFollowed) {
  TempDir dir;
  EstopStateFile file(dir.path, "slave");
  EstopStateFile elsewhere(dir.path + "/other", "slave");
  EstopRecord record;
  record.latched_at_ns = 99;
  ASSERT_TRUE(elsewhere.write(record));
  fs::create_symlink(elsewhere.path(), file.path());
  std::string problem;
  const auto read = file.read(kFallback, problem);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->latched_at_ns, kFallback);  // not the linked record's 99
  EXPECT_FALSE(problem.empty());
}

TEST(EstopStateFile, ADirectoryOrAFifoAtThePathIsEstoppedAndNothingBlocks) {
  TempDir dir;
  EstopStateFile file(dir.path, "slave");
  fs::create_directory(file.path());
  std::string problem;
  ASSERT_TRUE(file.read(kFallback, problem).has_value());
  EXPECT_NE(problem.find("directory"), std::string::npos) << problem;
  EXPECT_TRUE(file.remove());  // an empty directory is removed
  ASSERT_EQ(::mkfifo(file.path().c_str(), 0600), 0);
  const auto before = std::chrono::steady_clock::now();
  ASSERT_TRUE(file.read(kFallback, problem).has_value());  // opening a FIFO would block: never opened
  EXPECT_LT(std::chrono::steady_clock::now() - before, std::chrono::seconds(1));
  EXPECT_NE(problem.find("FIFO"), std::string::npos) << problem;
}

TEST(EstopStateFile, AFileWithoutARecordIsEstoppedSinceTheFallbackTime) {
  TempDir dir;
  EstopStateFile file(dir.path, "slave");
  std::ofstream(file.path()) << "estopped: cleared only by an operator RESET\n";  // the format before records
  std::string problem;
  const auto read = file.read(kFallback, problem);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->latched_at_ns, kFallback);
  EXPECT_FALSE(problem.empty());
  std::ofstream(file.path(), std::ios::trunc);  // empty
  ASSERT_TRUE(file.read(kFallback, problem).has_value());
}

TEST(EstopStateFile, ALinkPlantedAtTheTemporaryNameIsNotWrittenThrough) {
  TempDir dir;
  EstopStateFile file(dir.path, "slave");
  const std::string victim = dir.path + "/victim";
  std::ofstream(victim) << "precious\n";
  fs::create_symlink(victim, file.path() + ".tmp");
  ASSERT_TRUE(file.write(EstopRecord{}));
  std::ifstream in(victim);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "precious");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(file.path())));
}

TEST(EstopStateFile, TheStateDirectoryIsMadePrivate) {
  TempDir dir;
  fs::create_directories(dir.path);
  ::chmod(dir.path.c_str(), 0777);
  EstopStateFile file(dir.path, "slave");
  struct stat info {};
  ASSERT_EQ(::stat(dir.path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0700u);
}

TEST(EstopStateFile, AStateDirectoryOfAnotherUserStopsStartUp) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to give a directory to another user";
  const passwd* nobody = ::getpwnam("nobody");
  if (nobody == nullptr) GTEST_SKIP() << "no user 'nobody'";
  TempDir dir;
  fs::create_directories(dir.path);
  ASSERT_EQ(::chown(dir.path.c_str(), nobody->pw_uid, nobody->pw_gid), 0);
  try {
    EstopStateFile file(dir.path, "slave");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("belongs to uid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teleop::station
