#pragma once
// What every config-loader harness checks: the loader either returns or throws a ConfigError
// whose one-line message starts with "<file>:<line>:<column>: "; any other exception, crash, hang
// or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "teleop/config/config_error.hpp"
#include "teleop/config/config_node.hpp"

namespace teleop::fuzz {

/// Longest error message a loader may produce: values and keys are quoted shortened.
constexpr std::size_t kMaxMessageChars = 1500;

[[noreturn]] inline void findingAbort(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

inline bool isDigits(const std::string& text, std::size_t begin, std::size_t end) {
  if (begin >= end) return false;
  for (std::size_t i = begin; i < end; ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
  }
  return true;
}

/// "<file>:<line>:<column>: <problem>", one line, bounded length.
inline void checkMessage(const std::string& message, const std::string& file) {
  if (message.find('\n') != std::string::npos) findingAbort("error message spans lines: " + message);
  if (message.size() > kMaxMessageChars) findingAbort("error message too long: " + message.substr(0, 200));
  if (message.rfind(file + ":", 0) != 0) findingAbort("error message does not start with the file: " + message);
  const std::size_t line_begin = file.size() + 1;
  const std::size_t line_end = message.find(':', line_begin);
  if (line_end == std::string::npos || !isDigits(message, line_begin, line_end)) {
    findingAbort("error message has no line: " + message);
  }
  const std::size_t column_end = message.find(':', line_end + 1);
  if (column_end == std::string::npos || !isDigits(message, line_end + 1, column_end)) {
    findingAbort("error message has no column: " + message);
  }
}

/// Parses the fuzz input as the file `file` and hands it to `read`.
template <typename Read>
void runConfigLoader(const std::uint8_t* data, std::size_t size, const std::string& file, Read read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(config::ConfigNode::loadString(text, file));
  } catch (const config::ConfigError& e) {
    checkMessage(e.what(), file);
  }
}

inline void requireFinite(double value, const char* what) {
  if (!(value - value == 0.0)) findingAbort(std::string("accepted a non-finite ") + what);
}

}  // namespace teleop::fuzz
