#pragma once
// The bad test files (tests/data/bad_*): each starts with "# expect: TEXT", the text its error
// must contain.
#include <filesystem>
#include <fstream>
#include <string>

namespace teleop::test {

/// The TEXT of the file's "# expect: TEXT" first line; "" if it has none.
inline std::string expectedError(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string first_line;
  std::getline(in, first_line);
  const std::string marker = "# expect: ";
  return first_line.rfind(marker, 0) == 0 ? first_line.substr(marker.size()) : "";
}

}  // namespace teleop::test
