#pragma once
#include <functional>
#include <optional>
#include <string>
#include <typeinfo>
#include <vector>

namespace teleop::config {

class ParameterReader;

/// What a key holds in a config file.
enum class ParameterType {
  kNumber,   ///< a finite decimal
  kInteger,  ///< a decimal integer
  kBoolean,  ///< true | false
  kText,     ///< a non-empty string
  kChoice,   ///< one word of Parameter::choices
  kAngle,    ///< radians, a number or an expression of pi ("pi/2")
  kNumbers,  ///< a list of Parameter::count numbers
  kFile,     ///< a path, relative to the file that names it; the file must exist
  kSection,  ///< a map of keys, declared as their own section
  kList,     ///< a list of maps, each declared as the section "<key>[]"
  kAny,      ///< a value whose form the section's reader checks itself (security: open | a map)
};

/// One end of a range: `value` itself allowed (inclusive) or not.
struct Bound {
  double value = 0.0;
  bool inclusive = true;
};

/// The one declaration of a config key: its type, default, unit, bounds and meaning. The readers
/// (ParameterReader), the bounds checks and docs/parameters.md all come from these.
struct Parameter {
  std::string key;  ///< key inside its section
  ParameterType type = ParameterType::kNumber;
  bool required = false;     ///< false: the default applies when the key is absent
  std::string default_text;  ///< the default as the docs show it ("" for a required key)
  std::string unit;          ///< "s", "m", "deg", "Hz", ... ("" when none)
  std::optional<Bound> min;  ///< numbers, integers, every entry of kNumbers
  std::optional<Bound> max;
  std::vector<std::string> choices;  ///< kChoice
  std::size_t count = 0;             ///< kNumbers: how many
  std::string description;
  /// The field the key fills, when the table binds one (ParameterReader::readDeclared reads
  /// every bound key of a section); unbound keys are read by their section's reader. The
  /// target is an object of *bound_to's type.
  std::function<void(const ParameterReader&, void* target)> read_into;
  const std::type_info* bound_to = nullptr;

  /// True when `value` is within [min, max] as declared (finite numbers only). Real-time safe.
  bool inRange(double value) const;
  /// "a number in (0, 1000]", "an integer in [1, 1000]", "true or false", ...: what a value must
  /// be, as error messages and the docs say it.
  std::string expected() const;
};

/// The keys of one map in one kind of file, e.g. file "deployment", path "slave_station.ik".
/// List elements are named "<key>[]" (robot "dh[]").
struct ParameterSection {
  std::string file;  ///< deployment | scenario | robot | constraints
  std::string path;  ///< "" for the file's top level
  std::string description;
  std::vector<Parameter> parameters;

  /// The declaration of `key`; throws std::logic_error for a key the section does not declare
  /// (a reader asking for an undeclared key is a programming error).
  const Parameter& at(const std::string& key) const;
  /// "a, b, c": the declared keys, in declaration order.
  std::string keyList() const;
};

}  // namespace teleop::config
