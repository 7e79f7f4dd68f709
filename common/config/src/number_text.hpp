#pragma once
// Numbers written in a config file, parsed without locale, exceptions or recursion: every byte
// of the text must belong to the number, and a value that does not fit a double (or long long) is
// reported as out of range instead of thrown (std::stod) or rounded to infinity.
#include <string>
#include <string_view>

namespace teleop::config {

enum class ParseStatus {
  kOk,
  kSyntax,          ///< not a number of the expected form
  kOutOfRange,      ///< a number, but beyond what a double / long long holds
  kNotFinite,       ///< YAML's .inf / .nan, or a result that overflowed
  kDivisionByZero,  ///< an angle expression such as pi/0
};

/// A YAML 1.2 float: [+-] (digits [. digits] | . digits) [(e|E) [+-] digits], or .inf / .nan
/// (which give kNotFinite). Decimal only.
ParseStatus parseDouble(std::string_view text, double& value);

/// A decimal integer: [+-] digits.
ParseStatus parseInteger(std::string_view text, long long& value);

/// Radians as a plain number (parseDouble) or an expression of pi:
/// [sign] [coefficient [*]] pi [/ denominator], where coefficient and denominator are unsigned
/// decimals (digits [. digits]) and spaces may separate the parts: "pi/2", "-pi/2", "2*pi/3",
/// "-0.5pi". The result must be finite.
ParseStatus parseAngle(std::string_view text, double& value);

/// A number as error messages and the docs print it: shortest of %g with 6 digits ("0.25", "1e+06").
std::string formatNumber(double value);

}  // namespace teleop::config
