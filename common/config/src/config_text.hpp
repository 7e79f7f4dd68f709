#pragma once
// Checks on the raw text of a config file before it reaches the YAML parser, and the quoting of
// values in error messages (a 50,000-digit value or a value with a newline must still give a
// short, one-line message).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace teleop::config {

/// Config files are small hand-written YAML; anything larger is a wrong file (a recording, a
/// binary), refused before parsing so that parse time and memory stay bounded.
constexpr std::size_t kMaxConfigFileBytes = 1 << 20;  // [bytes]

/// What is wrong with a file's text, and where (1-based line and column, in bytes).
struct TextProblem {
  int line = 1;
  int column = 1;
  std::string problem;
  std::string expected;
};

/// The first NUL byte or invalid UTF-8 sequence, or a file over kMaxConfigFileBytes.
std::optional<TextProblem> findTextProblem(std::string_view text);

/// `text` for an error message: control and non-ASCII bytes escaped (\n, \xNN), and cut to
/// about `max_chars` with the full length noted when longer.
std::string printable(std::string_view text, std::size_t max_chars = 40);

}  // namespace teleop::config
