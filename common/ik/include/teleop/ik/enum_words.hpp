#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "teleop/ik/param_range.hpp"

namespace teleop::ik {

// The array next to each enum (kSlaveIkMethods, kMasterIkLaws, ...) and its toString() are the
// one table of the words config files use; these read it. Set-up only.

/// The value of `values` whose toString() is `word`; std::nullopt for any other word.
template <typename E, std::size_t N>
std::optional<E> fromWord(std::string_view word, const E (&values)[N]) {
  for (E value : values)
    if (word == toString(value)) return value;
  return std::nullopt;
}

/// throwInvalidParam(key, ..., "one of w1, w2, ...") unless `value` is one of `values` (an enum
/// cast from a number that is none of them).
template <typename E, std::size_t N>
void requireOneOf(E value, const E (&values)[N], std::string_view key) {
  std::string words;
  for (E v : values) {
    if (v == value) return;
    words += (words.empty() ? "" : ", ") + std::string(toString(v));
  }
  throwInvalidParam(key, static_cast<double>(static_cast<int>(value)), "one of " + words);
}

}  // namespace teleop::ik
