#pragma once
#include <string>
#include <string_view>

namespace teleop::ik {

/// One end of a parameter's allowed range: the value, and whether the value itself is allowed.
struct ParamBound {
  double value = 0.0;
  bool inclusive = true;
};
constexpr ParamBound atLeast(double v) { return {v, true}; }
constexpr ParamBound above(double v) { return {v, false}; }
constexpr ParamBound atMost(double v) { return {v, true}; }

/// The allowed range of one IK parameter, declared once as a constexpr next to its field in the
/// params struct: validate() checks it and the parameter table (common/config/src/parameter_table.cpp)
/// publishes it, so a file, the struct and docs/parameters.md cannot disagree.
struct ParamRange {
  ParamBound min;
  ParamBound max;

  /// False for NaN.
  constexpr bool contains(double v) const {
    return (min.inclusive ? v >= min.value : v > min.value) && (max.inclusive ? v <= max.value : v < max.value);
  }
  /// The same range in another unit, for a factor > 0 (degrees from radians: 180 / pi).
  constexpr ParamRange scaled(double factor) const {
    return {{min.value * factor, min.inclusive}, {max.value * factor, max.inclusive}};
  }
  /// "in (0, 100]". Set-up only.
  std::string text() const;
};

/// Throws std::invalid_argument "key = value: expected what", the one message format of every
/// params validate() (a loader puts "file:line: " before it). Set-up only.
[[noreturn]] void throwInvalidParam(std::string_view key, double value, std::string_view expected);
/// throwInvalidParam(key, value, range.text()) unless range contains value (NaN never). Set-up only.
void requireInRange(double value, const ParamRange& range, std::string_view key);

}  // namespace teleop::ik
