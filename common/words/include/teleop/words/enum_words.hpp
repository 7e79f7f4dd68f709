#pragma once
// The one table of an enum's words: each value with the word that logs, Status texts and config
// files use for it, declared once next to the enum and read both ways.
#include <cstddef>
#include <optional>
#include <string_view>

namespace teleop::words {

template <class E>
struct EnumWord {
  E value;
  const char* word;
};

/// The word of `value`; `fallback` for a value the table lacks (an enum cast from a number none
/// of its values has).
template <class E, std::size_t N>
constexpr const char* wordOf(E value, const EnumWord<E> (&table)[N], const char* fallback = "unknown") {
  for (const EnumWord<E>& entry : table)
    if (entry.value == value) return entry.word;
  return fallback;
}

/// The value whose word is `word`; std::nullopt for any other word.
template <class E, std::size_t N>
constexpr std::optional<E> valueOf(std::string_view word, const EnumWord<E> (&table)[N]) {
  for (const EnumWord<E>& entry : table)
    if (word == entry.word) return entry.value;
  return std::nullopt;
}

/// Whether `value` is one of the table's.
template <class E, std::size_t N>
constexpr bool isListed(E value, const EnumWord<E> (&table)[N]) {
  for (const EnumWord<E>& entry : table)
    if (entry.value == value) return true;
  return false;
}

}  // namespace teleop::words
