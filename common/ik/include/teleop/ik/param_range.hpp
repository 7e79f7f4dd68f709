#pragma once
#include <array>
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
  ParamRange range;       ///< in the field's unit (radians for a degrees key)
  const char* description = "";
  bool degrees = false;  ///< the field is in radians, its key in degrees (unit "deg")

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
/// A field in radians whose key is in degrees; `radians` is its range in the field's unit.
template <class S>
constexpr NumericField<S> degreesField(double S::*member, const char* key, ParamRange radians,
                                       const char* description) {
  return {member, nullptr, key, "deg", radians, description, true};
}

inline constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// requireInRange for every field of the list, each named by `prefix` and its key, a degrees key
/// with its value and range in degrees (as the file has them). Set-up only.
template <class S, class FieldList>
void requireInRanges(const S& s, const FieldList& fields, std::string_view prefix = "") {
  for (const NumericField<S>& field : fields) {
    const double scale = field.degrees ? kRadToDeg : 1.0;
    requireInRange(field.valueIn(s) * scale, field.range.scaled(scale), std::string(prefix) + field.key);
  }
}

/// Two field lists as one (a struct's own fields and those every struct of its kind has).
template <class S, std::size_t N, std::size_t M>
constexpr std::array<NumericField<S>, N + M> joinFields(const std::array<NumericField<S>, N>& first,
                                                        const std::array<NumericField<S>, M>& second) {
  std::array<NumericField<S>, N + M> joined{};
  for (std::size_t i = 0; i < N; ++i) joined[i] = first[i];
  for (std::size_t i = 0; i < M; ++i) joined[N + i] = second[i];
  return joined;
}

}  // namespace teleop::ik
