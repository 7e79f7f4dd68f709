#pragma once
#include <cstddef>
#include <optional>
#include <string_view>

namespace teleop::ik {

/// The value of `values` whose toString() is `word`; std::nullopt for any other word. The array
/// next to each enum (kSlaveIkMethods, kMasterIkLaws, ...) and its toString() are the one table of
/// the words config files use. Set-up only.
template <typename E, std::size_t N>
std::optional<E> fromWord(std::string_view word, const E (&values)[N]) {
  for (E value : values)
    if (word == toString(value)) return value;
  return std::nullopt;
}

}  // namespace teleop::ik
