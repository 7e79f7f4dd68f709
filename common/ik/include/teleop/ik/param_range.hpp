#pragma once
#include <cstddef>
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

/// One numeric field of a params struct S, declared once in a list next to S: the field, its key
/// (the config file's), unit, allowed range and meaning. S::validate() checks every field of the
/// list (requireInRanges) and the parameter table publishes each as a row, so a key, its bound
/// and its doc are written in one place.
template <class S>
struct NumericField {
  double S::*number = nullptr;  ///< the field, when it is a double
  int S::*integer = nullptr;    ///< the field, when it is an int
  const char* key = "";
  const char* unit = "";  ///< "" for a count or a ratio
  ParamRange range;
  const char* description = "";

  constexpr double valueIn(const S& s) const { return number ? s.*number : static_cast<double>(s.*integer); }
};
template <class S>
constexpr NumericField<S> numberField(double S::*member, const char* key, const char* unit, ParamRange range,
                                      const char* description) {
  return {member, nullptr, key, unit, range, description};
}
template <class S>
constexpr NumericField<S> integerField(int S::*member, const char* key, ParamRange range, const char* description) {
  return {nullptr, member, key, "", range, description};
}

/// requireInRange for every field of the list, each named by its key. Set-up only.
template <class S, std::size_t N>
void requireInRanges(const S& s, const NumericField<S> (&fields)[N]) {
  for (const NumericField<S>& field : fields) requireInRange(field.valueIn(s), field.range, field.key);
}

}  // namespace teleop::ik
