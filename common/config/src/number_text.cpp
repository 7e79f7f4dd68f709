#include "number_text.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

namespace teleop::config {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// Advances `i` over digits; returns how many.
size_t skipDigits(std::string_view text, size_t& i) {
  const size_t start = i;
  while (i < text.size() && isDigit(text[i])) ++i;
  return i - start;
}

void skipSpaces(std::string_view text, size_t& i) {
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
}

/// std::from_chars on text that the caller already checked to be a plain decimal number
/// (from_chars takes no leading '+').
ParseStatus convertDouble(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double parsed = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (error == std::errc::result_out_of_range) return ParseStatus::kOutOfRange;
  if (error != std::errc() || end != text.data() + text.size()) return ParseStatus::kSyntax;
  if (!std::isfinite(parsed)) return ParseStatus::kNotFinite;
  value = parsed;
  return ParseStatus::kOk;
}

/// An unsigned decimal digits [. digits] starting at i (the angle grammar's coefficient and
/// denominator); advances i past it. kSyntax when there are no digits at i.
ParseStatus scanUnsignedDecimal(std::string_view text, size_t& i, double& value) {
  const size_t start = i;
  if (skipDigits(text, i) == 0) return ParseStatus::kSyntax;
  if (i < text.size() && text[i] == '.') {
    ++i;
    skipDigits(text, i);
  }
  return convertDouble(text.substr(start, i - start), value);
}

bool isYamlInfinity(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  return text == ".inf" || text == ".Inf" || text == ".INF";
}

bool isYamlNan(std::string_view text) { return text == ".nan" || text == ".NaN" || text == ".NAN"; }

}  // namespace

ParseStatus parseDouble(std::string_view text, double& value) {
  if (isYamlInfinity(text) || isYamlNan(text)) return ParseStatus::kNotFinite;
  // Check the form first: from_chars alone would also take "inf", "nan" and hex digits.
  size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  size_t mantissa_digits = skipDigits(text, i);
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa_digits += skipDigits(text, i);
  }
  if (mantissa_digits == 0) return ParseStatus::kSyntax;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (skipDigits(text, i) == 0) return ParseStatus::kSyntax;
  }
  if (i != text.size()) return ParseStatus::kSyntax;
  return convertDouble(text, value);
}

ParseStatus parseInteger(std::string_view text, long long& value) {
  size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  if (skipDigits(text, i) == 0 || i != text.size()) return ParseStatus::kSyntax;
  if (text.front() == '+') text.remove_prefix(1);
  long long parsed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);
  if (error == std::errc::result_out_of_range) return ParseStatus::kOutOfRange;
  if (error != std::errc() || end != text.data() + text.size()) return ParseStatus::kSyntax;
  value = parsed;
  return ParseStatus::kOk;
}

ParseStatus parseAngle(std::string_view text, double& value) {
  if (text.find("pi") == std::string_view::npos) return parseDouble(text, value);
  size_t i = 0;
  skipSpaces(text, i);
  bool negative = false;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
    negative = text[i] == '-';
    ++i;
    skipSpaces(text, i);
  }
  double coefficient = 1.0;
  if (i < text.size() && isDigit(text[i])) {
    const ParseStatus status = scanUnsignedDecimal(text, i, coefficient);
    if (status != ParseStatus::kOk) return status;
    skipSpaces(text, i);
    if (i < text.size() && text[i] == '*') {
      ++i;
      skipSpaces(text, i);
    }
  }
  if (text.substr(i, 2) != "pi") return ParseStatus::kSyntax;
  i += 2;
  skipSpaces(text, i);
  double denominator = 1.0;
  if (i < text.size() && text[i] == '/') {
    ++i;
    skipSpaces(text, i);
    const ParseStatus status = scanUnsignedDecimal(text, i, denominator);
    if (status != ParseStatus::kOk) return status;
    if (denominator == 0.0) return ParseStatus::kDivisionByZero;
    skipSpaces(text, i);
  }
  if (i != text.size()) return ParseStatus::kSyntax;
  const double result = (negative ? -1.0 : 1.0) * coefficient * M_PI / denominator;
  if (!std::isfinite(result)) return ParseStatus::kNotFinite;
  value = result;
  return ParseStatus::kOk;
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace teleop::config
